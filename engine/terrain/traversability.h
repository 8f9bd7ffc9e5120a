// Traversability of a plane grid: acceptable cells, safe moves between them,
// drop-offs, and the connected regions a robot can drive through.
#pragma once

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

struct Traversability {
  double slope_limit_deg = 0;  // min(base / mean points per valid cell, robot cap)
  std::vector<bool> acceptable;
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

// Acceptable: valid, slope and neighbour angle below the limit, and at least
// one valid 8-neighbour. Edge between acceptable 4-neighbours: normals within
// max_normal_difference_deg and border step below max_border_dropoff_m.
// Regions: union-find over all cells; area = sum of cell area_m2.
Traversability analyze_traversability(const PlaneGrid& grid, const TerrainParams& params,
                                      TraversabilityScratch& scratch);
Traversability analyze_traversability(const PlaneGrid& grid, const TerrainParams& params);

}  // namespace nadir
