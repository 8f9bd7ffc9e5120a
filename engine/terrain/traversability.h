// Traversability of a plane grid: acceptable cells, safe moves between them,
// drop-offs, and the connected regions a robot can drive through.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/terrain/plane_grid.h"
#include "engine/terrain/terrain_params.h"

namespace nadir {

// A move from a cell to its 4-neighbour is safe when the graph has that edge.
struct SafeMoves {
  bool right = false, down = false, left = false, up = false;
};

// Two acceptable 4-adjacent cells whose planes are more than
// max_border_dropoff_m apart along their shared border.
struct DropOff {
  int cell_a = 0, cell_b = 0;  // indices into PlaneGrid::cells, cell_a < cell_b
  double step_m = 0;           // largest |z_a - z_b| along the shared border
};

struct Region {
  int id = 0;  // its index in Traversability::regions
  double area_m2 = 0;
  std::vector<int> cells;  // ascending cell indices
};

// Why a cell is or is not acceptable: the first test it fails, in this order
// (a cell failing both the slope and the neighbour test is kSlopeAndNeighbour).
enum class CellVerdict : std::uint8_t {
  kAcceptable,
  kNoPlane,            // too few points or degenerate: no plane
  kNoNeighbour,        // no valid 8-neighbour to compare with
  kSlope,              // slope over its limit, neighbour angle within
  kNeighbourAngle,     // neighbour angle over its limit, slope within
  kSlopeAndNeighbour,  // both over
};
inline constexpr int kCellVerdictCount = 6;
const char* cell_verdict_name(CellVerdict v);

struct Traversability {
  double slope_limit_deg = 0;  // min(base / mean points per valid cell, robot cap)
  std::vector<bool> acceptable;
  std::vector<CellVerdict> verdict;  // one per cell; acceptable[i] == (verdict[i] == kAcceptable)
  std::vector<SafeMoves> safe;
  std::vector<int> region_of_cell;  // index into regions, -1 = none
  std::vector<Region> regions;      // sorted by area descending
  int largest_region = -1;          // index into regions or -1
  std::vector<DropOff> dropoffs;    // every drop-off, also inside a region
};

// analyze_traversability's scratch memory (the union-find forest), kept
// between calls by its owner (an AnalysisWorkspace holds one).
struct TraversabilityScratch {
  std::vector<int> parent, size, root_region;
};

// The slope a cell must stay under: the grid's limit widened by
// noise_tolerance_sigmas times the cell's support_slope_sigma_deg (at most
// max_noise_widening_deg), never above robot_slope_limit_deg.
double cell_slope_limit_deg(const CellPlane& cell, double grid_limit_deg,
                            const TerrainParams& params);

// Acceptable: valid, at least one valid 8-neighbour, the support plane's
// slope below cell_slope_limit_deg and neighbor_test_deg below the grid's
// limit (the thesis' test with the default noise and support off). Edge between acceptable
// 4-neighbours: normals within max_normal_difference_deg and border step below
// max_border_dropoff_m. Regions: union-find over all cells; area = sum of cell area_m2.
Traversability analyze_traversability(const PlaneGrid& grid, const TerrainParams& params,
                                      TraversabilityScratch& scratch);
Traversability analyze_traversability(const PlaneGrid& grid, const TerrainParams& params);

}  // namespace nadir
