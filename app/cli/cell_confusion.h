// The per-cell confusion of experiment-sites (issue 11): every grid cell of a
// capture judged by the simulator's true terrain over its whole footprint
// against the analysis' verdict: truly flat cells rejected (and why), cells
// without points, clearly unsafe cells accepted.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/sim/world.h"
#include "engine/terrain/traversability.h"
#include "mission/mission_model.h"

namespace nadir::cli {

// What the truth calls flat and clearly unsafe.
struct CellTruthLimits {
  // Truly flat: true slope <= the analysis' own slope limit for that capture
  // (Traversability::slope_limit_deg, the limit the cell is meant to pass)
  // and largest residual from the true plane <= flat_step_m.
  double flat_step_m = 0.04;
  // Clearly unsafe: true slope > unsafe_slope_deg or a residual > unsafe_step_m.
  double unsafe_slope_deg = 10;
  double unsafe_step_m = 0.06;
  double partial_points = 300;  // "too few points" below this (a full cell has about 340)
  double near_cable_m = 0.10;   // a rejection "beside a cable": this close to its projection
  double sample_m = 0.01;       // spacing of the true height samples over a cell
};

// A clearly unsafe cell that the analysis accepted, for the report.
struct UnsafeAccepted {
  std::uint64_t seed = 0;
  int view = 0, row = 0, col = 0, points = 0;
  double true_slope_deg = 0, true_step_m = 0, slope_deg = 0;
};

struct CellConfusionTotals {
  int cells = 0;                 // grid cells with a footprint (both views)
  int cells_without_points = 0;  // no plane (too few points or degenerate)
  int flat = 0, flat_with_points = 0, flat_rejected = 0;
  int unsafe_with_points = 0, unsafe_accepted = 0;
  // The flat rejections by the test that failed (a partition, by CellVerdict).
  std::array<int, kCellVerdictCount> flat_rejected_by{};
  // ... and where they lie (overlapping): under partial_points points, beside
  // a cell without points or the image edge, near an elevated cable.
  int rejected_partial = 0, rejected_beside_empty = 0, rejected_near_cable = 0;
  // Truly flat cells with points and true slope under 1 deg: the measured
  // slope (deg) and the measured slope over the noise model's sigma.
  std::vector<double> level_slope_deg, level_slope_over_sigma;
  std::vector<UnsafeAccepted> unsafe;
  void add(const CellConfusionTotals& o);
  double flat_rejected_percent() const;
  double without_points_percent() const;
};

// Every cell of one capture (view 1 or 2, or 3: the fused map) of mission
// seed `seed`; with `analysed` (one flag per cell), only the flagged cells.
CellConfusionTotals capture_cell_confusion(const sim::World& world, const CaptureOutcome& capture,
                                           const CellTruthLimits& limits, std::uint64_t seed,
                                           int view,
                                           const std::vector<std::uint8_t>* analysed = nullptr);

// The fused map's cells whose centre either view saw (inside its image, at
// the map's median depth): the area the map was made of.
std::vector<std::uint8_t> fused_cells_seen(const CaptureOutcome& map, const CaptureOutcome& first,
                                           const CaptureOutcome& second);

// Percentiles (nearest rank) of a sample; NaN when empty.
double percentile(std::vector<double> v, double q);

}  // namespace nadir::cli
