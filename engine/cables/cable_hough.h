// The Hough stage of cable detection: edge pixels vote for lines one
// accumulator angle at a time; the cells above the vote threshold are kept,
// strongest first. Internal to engine/cables (cable_detector.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/cables/cable_params.h"

namespace nadir::cable_hough {

// Edge pixels as parallel arrays (the Hough loop streams over col/row).
struct Edges {
  std::vector<float> col, row, g_col, g_row, z;
  std::size_t size() const { return col.size(); }
  void clear() {
    col.clear();
    row.clear();
    g_col.clear();
    g_row.clear();
    z.clear();
  }
};

// A line with its normal angle in [0, 180) and a signed rho: one value per
// line, which halves the voting against the thesis' [0, 360) x rho >= 0.
struct Line {
  double theta_deg = 0;
  double rho_px = 0;
  int votes = 0;
};

// The accumulator's geometry. It is voted one angle (row) at a time and only
// the cells scoring above min_votes are kept, so it never exists whole.
struct Accumulator {
  int n_theta = 0, n_rho = 0;
  double theta_step_deg = 0, rho_bin_px = 0, rho_offset_px = 0;
  int window = 1;  // fine rho bins a line's score sums over

  Line line(std::size_t cell, std::uint32_t score) const {
    const int t = int(cell / std::size_t(n_rho)), r = int(cell % std::size_t(n_rho));
    Line l;
    l.theta_deg = t * theta_step_deg;
    l.rho_px = (r + 0.5 * window) * rho_bin_px - rho_offset_px;
    l.votes = int(score);
    return l;
  }
};

// Scratch of the voting, kept between detections (see CableScratch).
struct HoughScratch {
  std::vector<int> rho_index;                                // per edge, for one angle
  std::vector<float> cos_sin;                                // per angle
  double table_step_deg = 0;                                 // the angle step cos_sin was made for
  std::vector<std::uint32_t> partial, plain, score;          // one accumulator row
  std::vector<std::pair<std::uint32_t, std::size_t>> cells;  // (score, cell) above min_votes
};

Accumulator accumulator_for(int width, int height, const CableParams& p);

// Votes every edge pixel at every angle and collects (score, cell) in
// b.cells for the cells scoring above min_votes, in cell order.
void vote(const Edges& e, const Accumulator& acc, std::uint32_t min_votes, HoughScratch& b);

// The candidate cells strongest first (ties: lower cell first), at most
// kMaxCandidateCells of them.
void sort_candidates(std::vector<std::pair<std::uint32_t, std::size_t>>& cells);

}  // namespace nadir::cable_hough
