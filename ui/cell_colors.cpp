// Cell colours by mode.
#include "ui/cell_colors.h"

#include <algorithm>
#include <cmath>

#include "engine/analysis/site_overlay.h"

namespace nadir::ui {

const char* cell_coloring_name(CellColoring c) {
  switch (c) {
    case CellColoring::Slope:
      return "slope";
    case CellColoring::NeighborAngle:
      return "neighbour angle";
    case CellColoring::Acceptability:
      return "acceptability";
    case CellColoring::Kurtosis:
      return "kurtosis";
    case CellColoring::Traversability:
      return "traversability";
  }
  return "?";
}

Rgb rgb_from_bgr(const cv::Scalar& bgr) {
  auto u8 = [](double v) { return std::uint8_t(std::clamp(v, 0.0, 255.0)); };
  return {u8(bgr[2]), u8(bgr[1]), u8(bgr[0])};
}

Rgb ramp(double f) {
  if (!std::isfinite(f)) return kInvalidCell;
  f = std::clamp(f, 0.0, 1.0);
  // green -> yellow at 0.5 -> red
  const double r = f < 0.5 ? 2 * f : 1.0;
  const double g = f < 0.5 ? 1.0 : 2 * (1 - f);
  return {std::uint8_t(40 + 200 * r), std::uint8_t(40 + 160 * g), 40};
}

Rgb cell_color(const SiteAnalysis& a, int i, CellColoring coloring) {
  if (i < 0 || std::size_t(i) >= a.grid.cells.size()) return kInvalidCell;
  const CellPlane& c = a.grid.cells[std::size_t(i)];
  if (!c.valid) return kInvalidCell;
  const Traversability& t = a.traversability;
  const double limit = t.slope_limit_deg > 0 ? t.slope_limit_deg : 10;
  const bool acceptable = std::size_t(i) < t.acceptable.size() && t.acceptable[std::size_t(i)];
  switch (coloring) {
    case CellColoring::Slope:
      return ramp(c.slope_deg / (2 * limit));
    case CellColoring::NeighborAngle:
      return ramp(c.neighbor_angle_deg / (2 * limit));
    case CellColoring::Acceptability:
      return rgb_from_bgr(acceptable ? overlay_colors::kAcceptable : overlay_colors::kUnacceptable);
    case CellColoring::Kurtosis:
      return std::isfinite(c.kurtosis) ? ramp(std::abs(c.kurtosis) / 6) : kInvalidCell;
    case CellColoring::Traversability: {
      const int region =
          std::size_t(i) < t.region_of_cell.size() ? t.region_of_cell[std::size_t(i)] : -1;
      if (region >= 0 && region == t.largest_region)
        return rgb_from_bgr(overlay_colors::kLargestRegion);
      return rgb_from_bgr(acceptable ? overlay_colors::kAcceptable : overlay_colors::kUnacceptable);
    }
  }
  return kInvalidCell;
}

}  // namespace nadir::ui
