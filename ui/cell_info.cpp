// Tooltip text for a cell.
#include "ui/cell_info.h"

#include <cmath>
#include <cstdio>

namespace nadir::ui {
namespace {

std::string format(const char* fmt, double a, double b = 0) {
  char text[160];
  std::snprintf(text, sizeof text, fmt, a, b);
  return text;
}

}  // namespace

int cell_at_pixel(const PlaneGrid& grid, double row_px, double col_px) {
  if (grid.cells.empty() || row_px < 0 || col_px < 0 || row_px >= grid.height_px ||
      col_px >= grid.width_px)
    return -1;
  return grid.cell_index_of_pixel(row_px, col_px);
}

std::string safe_moves_text(const SafeMoves& m) {
  std::string text;
  auto add = [&](bool ok, const char* name) {
    if (ok) text += (text.empty() ? "" : ", ") + std::string(name);
  };
  add(m.up, "up");
  add(m.right, "right");
  add(m.down, "down");
  add(m.left, "left");
  return text.empty() ? "none" : text;
}

std::vector<std::string> cell_info_lines(const SiteAnalysis& a, int row, int col) {
  const PlaneGrid& g = a.grid;
  if (row < 0 || col < 0 || row >= g.rows || col >= g.cols) return {};
  const std::size_t i = std::size_t(row * g.cols + col);
  const CellPlane& c = g.cells[i];
  const Traversability& t = a.traversability;
  std::vector<std::string> lines;
  lines.push_back("Cell row " + std::to_string(row) + ", col " + std::to_string(col));
  if (!c.valid) {
    lines.push_back("no plane (" + std::to_string(c.points) + " points)");
    return lines;
  }
  lines.push_back(
      format("slope %.1f deg, neighbour angle %.1f deg", c.slope_deg, c.neighbor_angle_deg));
  lines.push_back(format("limit %.1f deg", t.slope_limit_deg));
  lines.push_back(std::to_string(c.points) + format(" points, area %.3f m^2", c.area_m2));
  const bool acceptable = i < t.acceptable.size() && t.acceptable[i];
  const int region = i < t.region_of_cell.size() ? t.region_of_cell[i] : -1;
  std::string where = acceptable ? "acceptable" : "not acceptable";
  if (region >= 0 && region == t.largest_region)
    where += ", largest traversable region";
  else if (region >= 0)
    where += ", a smaller region";
  lines.push_back(where);
  if (i < t.safe.size()) lines.push_back("safe moves: " + safe_moves_text(t.safe[i]));
  if (std::isfinite(c.kurtosis)) lines.push_back(format("kurtosis %.2f", c.kurtosis));
  return lines;
}

}  // namespace nadir::ui
