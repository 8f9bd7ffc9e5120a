// Serialises a SiteAnalysis; NaN (cells without a plane) becomes null.
#include "engine/analysis/analysis_json.h"

#include <cmath>

namespace nadir {
namespace {

nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json cell_to_json(const SiteAnalysis& a, std::size_t index) {
  const CellPlane& cell = a.grid.cells[index];
  const Traversability& t = a.traversability;
  const SafeMoves& safe = t.safe[index];
  const int region = t.region_of_cell[index];
  return {
      {"row", cell.row},
      {"col", cell.col},
      {"points", cell.points},
      {"valid", cell.valid},
      {"slope_deg", cell.valid ? number_or_null(cell.slope_deg) : nullptr},
      {"neighbor_angle_deg", cell.valid ? number_or_null(cell.neighbor_angle_deg) : nullptr},
      {"acceptable", bool(t.acceptable[index])},
      {"region", region >= 0 ? nlohmann::json(region) : nlohmann::json(nullptr)},
      {"area_m2", cell.valid ? number_or_null(cell.area_m2) : nullptr},
      {"safe", {{"right", safe.right}, {"down", safe.down}, {"left", safe.left}, {"up", safe.up}}},
  };
}

nlohmann::json largest_region_to_json(const SiteAnalysis& a) {
  const Traversability& t = a.traversability;
  if (t.largest_region < 0) return nullptr;
  const Region& region = t.regions[std::size_t(t.largest_region)];
  return {{"id", region.id}, {"area_m2", region.area_m2}, {"cells", region.cells.size()}};
}

nlohmann::json site_to_json(const SiteRecommendation& site) {
  if (!site.found) return {{"found", false}, {"reason", site.reason}};
  return {{"found", true}, {"row", site.row}, {"col", site.col}, {"clearance_m", site.clearance_m}};
}

}  // namespace

nlohmann::json cable_to_json(const Cable& cable) {
  return {{"orientation_deg", cable.orientation_deg},
          {"theta_deg", cable.theta_deg},
          {"rho_px", cable.rho_px},
          {"votes", cable.votes},
          {"class", cable.cls == CableClass::Primary ? "primary" : "secondary"},
          {"pixels", cable.pixels.size()}};
}

namespace {

// The cable's 3D model: enough to redraw it and measure from it.
nlohmann::json cable_line_to_json(const CableLine& l) {
  return {{"point_m", {l.x0_m, l.y0_m}},
          {"direction", {l.dir_x, l.dir_y}},
          {"span_m", {l.s_min_m, l.s_max_m}},
          {"height_coefficients", {l.a, l.b, l.c}},
          {"height_ends_m", {l.height_at_m(l.s_min_m), l.height_at_m(l.s_max_m)}},
          {"min_height_m", l.min_height_m()},
          {"sag_m", l.sag_m},
          {"rms_m", l.rms_m},
          {"points", l.points}};
}

nlohmann::json cable_ground_to_json(const CableGround& g) {
  // At most kMaxGroundPoints of the points under it, evenly spaced along
  // its pixels: enough to redraw and measure it, small in the archive.
  constexpr std::size_t kMaxGroundPoints = 64;
  nlohmann::json below = nlohmann::json::array();
  const std::size_t n = g.below_m.size();
  const std::size_t step = std::max<std::size_t>(1, (n + kMaxGroundPoints - 1) / kMaxGroundPoints);
  for (std::size_t k = 0; k < n; k += step) below.push_back({g.below_m[k].x_m, g.below_m[k].y_m});
  nlohmann::json j = {
      {"height_m", g.height_m}, {"elevated_points", g.elevated_points}, {"below_m", below}};
  if (g.line.fitted) j["line"] = cable_line_to_json(g.line);
  return j;
}

}  // namespace

nlohmann::json site_analysis_to_json(const SiteAnalysis& a, const PointCloud& cloud,
                                     const CloudSource& source, const AnalysisParams& params) {
  nlohmann::json cells = nlohmann::json::array();
  for (std::size_t i = 0; i < a.grid.cells.size(); ++i) cells.push_back(cell_to_json(a, i));
  nlohmann::json cables = nlohmann::json::array();
  for (const Cable& cable : a.cables.cables) cables.push_back(cable_to_json(cable));
  nlohmann::json grounds = nlohmann::json::array();
  for (const CableGround& g : a.cable_grounds) grounds.push_back(cable_ground_to_json(g));
  nlohmann::json dropoffs = nlohmann::json::array();
  for (const DropOff& d : a.traversability.dropoffs)
    dropoffs.push_back({{"cell_a", d.cell_a}, {"cell_b", d.cell_b}, {"step_m", d.step_m}});
  return {
      {"input",
       {{"path", source.path},
        {"format", source.format},
        {"points", cloud.points.size()},
        {"width", cloud.width},
        {"height", cloud.height}}},
      {"params", analysis_params_to_json(params)},
      {"grid",
       {{"rows", a.grid.rows},
        {"cols", a.grid.cols},
        {"density", a.grid.mean_points_per_cell},
        {"slope_limit_deg", a.traversability.slope_limit_deg}}},
      {"cells", std::move(cells)},
      {"regions", a.traversability.regions.size()},
      {"largest_region", largest_region_to_json(a)},
      {"dropoffs", std::move(dropoffs)},
      {"site", site_to_json(a.site)},
      {"cables", std::move(cables)},
      // Where each cable is over the ground (camera x/y, metres) and how
      // high: one per cable above, then (on a fused map) those of the other view.
      {"cable_grounds", std::move(grounds)},
      {"timings_ms",
       {{"planes", a.timings.planes_ms},
        {"cables", a.timings.cables_ms},
        {"traversability", a.timings.traversability_ms},
        {"site", a.timings.site_ms},
        {"total", a.timings.total_ms},
        {"total_cpu", a.timings.total_cpu_ms},
        // What "total" spans: the analysis stages only, never the loading.
        {"total_covers", kAnalysisTotalCovers}}},
  };
}

}  // namespace nadir
