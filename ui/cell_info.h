// The numbers of one terrain cell as the scene view's tooltip shows them,
// and the mapping from image pixels to cells.
#pragma once

#include <string>
#include <vector>

#include "engine/analysis/site_analysis.h"

namespace nadir::ui {

// Cell index under image pixel (row_px, col_px), or -1 outside the image or
// without a grid.
int cell_at_pixel(const PlaneGrid& grid, double row_px, double col_px);

// "right, down" / "none": the safe moves from a cell.
std::string safe_moves_text(const SafeMoves& moves);

// Tooltip lines: cell, slope and neighbour angle (with the limit), points,
// area, acceptability, region, safe moves, kurtosis.
std::vector<std::string> cell_info_lines(const SiteAnalysis& analysis, int row, int col);

}  // namespace nadir::ui
