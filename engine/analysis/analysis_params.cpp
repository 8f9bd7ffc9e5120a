// JSON for AnalysisParams. Loading merges the file over the defaults and is
// strict about what it merges: an unknown key is a typo the operator must
// hear about, not a silently ignored setting.
#include "engine/analysis/analysis_params.h"

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "engine/common/file_bytes.h"

namespace nadir {

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TerrainParams, grid_rows, grid_cols, min_points_per_cell,
                                   density_limit_base, robot_slope_limit_deg, stereo_baseline_m,
                                   disparity_sigma_px, noise_tolerance_sigmas,
                                   max_noise_widening_deg, slope_support_radius_cells,
                                   median_neighbor_angle, max_normal_difference_deg,
                                   max_border_dropoff_m, compute_kurtosis)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CableParams, height_scale, height_clamp, sobel_threshold,
                                   theta_bins, rho_bins, min_votes, primary_ratio, secondary_ratio,
                                   secondary_min_rho_separation_bins, theta_subdivisions,
                                   rho_subdivisions, secondary_min_orientation_separation_deg,
                                   require_paired_edges, max_cable_width_m, min_pair_fraction,
                                   max_candidate_lines, max_occlusion_fill_px, thesis_vote_rule,
                                   max_cables, further_cable_ratio, max_shared_support)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CableMatchParams, expected_rotation_deg, tolerance_deg)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SiteParams, robot_length_m, robot_width_m, margin_m, sway_deg,
                                   room_on_acceptable_cells, require_room, max_cell_slope_deg,
                                   min_disc_coverage, max_tilt_deg, max_step_m, step_bin_m,
                                   min_disc_points, cable_clearance_m)

namespace {

const char* type_name(const nlohmann::json& j) {
  if (j.is_boolean()) return "a boolean";
  if (j.is_number()) return "a number";
  return j.type_name();
}

bool same_kind(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() && b.is_number()) return !(a.is_number_integer() && b.is_number_float());
  return a.type() == b.type();
}

// An integer parameter must fit an int: nlohmann would wrap 4294967297 to 1.
bool fits_int(const nlohmann::json& v) {
  if (v.is_number_unsigned()) return v.get<std::uint64_t>() <= std::uint64_t(INT_MAX);
  if (v.is_number_integer())
    return v.get<std::int64_t>() >= INT_MIN && v.get<std::int64_t>() <= INT_MAX;
  return true;
}

// Checks `user` against the shape of `defaults` and writes the merge into it.
Status merge_checked(nlohmann::json& defaults, const nlohmann::json& user, const std::string& path,
                     const std::string& source) {
  if (!user.is_object())
    return Error{source + ": " + (path.empty() ? "top level" : path) +
                 ": expected an object, found " + type_name(user)};
  for (const auto& [key, value] : user.items()) {
    const std::string where = path.empty() ? key : path + "." + key;
    if (!defaults.contains(key)) return Error{source + ": " + where + ": unknown parameter"};
    nlohmann::json& target = defaults[key];
    if (target.is_object()) {
      if (Status s = merge_checked(target, value, where, source); !s) return s;
      continue;
    }
    if (!same_kind(target, value))
      return Error{source + ": " + where + ": expected " + type_name(target) +
                   (target.is_number_integer() ? " (integer)" : "") + ", found " +
                   type_name(value)};
    if (target.is_number_integer() && !fits_int(value))
      return Error{source + ": " + where + ": " + value.dump() + " does not fit an integer"};
    target = value;
  }
  return Ok{};
}

// Every number gets a range: values that would make the analysis
// meaningless, and limits that bound its memory and time.
class RangeCheck {
 public:
  explicit RangeCheck(const std::string& source) : source_(source) {}
  void integer(const char* field, int v, int lo, int hi) {
    if (error_.empty() && (v < lo || v > hi))
      error_ = source_ + ": " + field + ": " + std::to_string(v) + " is outside " +
               std::to_string(lo) + ".." + std::to_string(hi);
  }
  // [lo, hi], or (lo, hi] when lo_open.
  void real(const char* field, double v, double lo, double hi, bool lo_open = false) {
    if (!error_.empty()) return;
    const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
    if (!ok)
      error_ = source_ + ": " + field + ": " + number(v) + " is outside " + (lo_open ? "(" : "[") +
               number(lo) + ", " + number(hi) + "]";
  }
  void fail(const std::string& message) {
    if (error_.empty()) error_ = source_ + ": " + message;
  }
  Status status() const { return error_.empty() ? Status(Ok{}) : Status(Error{error_}); }

 private:
  static std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
  }
  std::string source_, error_;
};

// The Hough accumulator holds about theta_bins * theta_subdivisions *
// rho_bins * rho_subdivisions * 1.4 cells of 4 bytes (the defaults: 0.6 M);
// this bound keeps it under 100 MB.
constexpr double kMaxHoughCells = double(1 << 24);

Status check_ranges(const AnalysisParams& p, const std::string& source) {
  RangeCheck r(source);
  const TerrainParams& t = p.terrain;
  r.integer("terrain.grid_rows", t.grid_rows, 1, 480);
  r.integer("terrain.grid_cols", t.grid_cols, 1, 640);
  r.integer("terrain.min_points_per_cell", t.min_points_per_cell, 3, 1000000);
  r.real("terrain.density_limit_base", t.density_limit_base, 0, 1e6, true);
  r.real("terrain.robot_slope_limit_deg", t.robot_slope_limit_deg, 0, 89.9, true);
  r.real("terrain.stereo_baseline_m", t.stereo_baseline_m, 0, 100);
  r.real("terrain.disparity_sigma_px", t.disparity_sigma_px, 0, 100);
  r.real("terrain.noise_tolerance_sigmas", t.noise_tolerance_sigmas, 0, 100);
  r.real("terrain.max_noise_widening_deg", t.max_noise_widening_deg, 0, 90);
  r.integer("terrain.slope_support_radius_cells", t.slope_support_radius_cells, 0, 5);
  r.real("terrain.max_normal_difference_deg", t.max_normal_difference_deg, 0, 180);
  r.real("terrain.max_border_dropoff_m", t.max_border_dropoff_m, 0, 100, true);
  const CableParams& c = p.cables;
  r.real("cables.height_scale", c.height_scale, 0, 1e4, true);
  r.real("cables.height_clamp", c.height_clamp, -1e6, 0);
  r.real("cables.sobel_threshold", c.sobel_threshold, 0, 1e6);
  r.integer("cables.theta_bins", c.theta_bins, 4, 3600);
  r.integer("cables.rho_bins", c.rho_bins, 4, 10000);
  r.integer("cables.min_votes", c.min_votes, 0, 100000000);
  r.real("cables.primary_ratio", c.primary_ratio, 0, 1);
  r.real("cables.secondary_ratio", c.secondary_ratio, 0, 1);
  r.integer("cables.secondary_min_rho_separation_bins", c.secondary_min_rho_separation_bins, 0,
            10000);
  r.integer("cables.theta_subdivisions", c.theta_subdivisions, 1, 64);
  r.integer("cables.rho_subdivisions", c.rho_subdivisions, 1, 16);
  r.real("cables.secondary_min_orientation_separation_deg",
         c.secondary_min_orientation_separation_deg, 0, 90);
  r.real("cables.max_cable_width_m", c.max_cable_width_m, 0, 10, true);
  r.real("cables.min_pair_fraction", c.min_pair_fraction, 0, 1);
  r.integer("cables.max_candidate_lines", c.max_candidate_lines, 1, 1024);
  r.real("cables.max_occlusion_fill_px", c.max_occlusion_fill_px, 0, 10000);
  r.integer("cables.max_cables", c.max_cables, 1, 64);
  r.real("cables.further_cable_ratio", c.further_cable_ratio, 0, 1);
  r.real("cables.max_shared_support", c.max_shared_support, 0, 1);
  // Angle steps finer than 0.05 deg cost time per edge pixel without
  // resolving anything more; the cell count bounds memory.
  const double angles = double(c.theta_bins) * c.theta_subdivisions;
  const double cells = angles * double(c.rho_bins) * c.rho_subdivisions;
  if (angles > 7200)
    r.fail("cables.theta_bins x cables.theta_subdivisions: " + std::to_string(int(angles)) +
           " angle steps, more than 7200 (0.05 deg)");
  if (cells > kMaxHoughCells)
    r.fail("cables: theta_bins x theta_subdivisions x rho_bins x rho_subdivisions = " +
           std::to_string(static_cast<long long>(cells)) + " Hough cells, more than " +
           std::to_string(static_cast<long long>(kMaxHoughCells)));
  r.real("matching.expected_rotation_deg", p.matching.expected_rotation_deg, -360, 360);
  r.real("matching.tolerance_deg", p.matching.tolerance_deg, 0, 90);
  const SiteParams& s = p.site;
  r.real("site.robot_length_m", s.robot_length_m, 0, 10, true);
  r.real("site.robot_width_m", s.robot_width_m, 0, 10, true);
  r.real("site.margin_m", s.margin_m, 0, 5);
  r.real("site.sway_deg", s.sway_deg, 0, 30);
  r.real("site.max_cell_slope_deg", s.max_cell_slope_deg, 0, 90, true);
  r.real("site.min_disc_coverage", s.min_disc_coverage, 0, 1);
  r.real("site.max_tilt_deg", s.max_tilt_deg, 0, 45, true);
  r.real("site.max_step_m", s.max_step_m, 0, 1, true);
  r.real("site.step_bin_m", s.step_bin_m, 0.005, 1, true);
  r.integer("site.min_disc_points", s.min_disc_points, 3, 10000000);
  r.real("site.cable_clearance_m", s.cable_clearance_m, 0, 10);
  return r.status();
}

}  // namespace

nlohmann::json analysis_params_to_json(const AnalysisParams& params) {
  return {{"terrain", params.terrain},
          {"cables", params.cables},
          {"matching", params.matching},
          {"site", params.site}};
}

Expected<AnalysisParams> analysis_params_from_json(const nlohmann::json& json,
                                                   const std::string& source_name) {
  nlohmann::json merged = analysis_params_to_json(AnalysisParams{});
  if (Status s = merge_checked(merged, json, "", source_name); !s) return s.error();
  try {
    AnalysisParams params;
    merged.at("terrain").get_to(params.terrain);
    merged.at("cables").get_to(params.cables);
    merged.at("matching").get_to(params.matching);
    merged.at("site").get_to(params.site);
    if (Status s = check_ranges(params, source_name); !s) return s.error();
    return params;
  } catch (const nlohmann::json::exception& e) {
    return Error{source_name + ": " + e.what()};
  }
}

Expected<AnalysisParams> load_analysis_params(const std::string& path) {
  auto bytes = read_file_bytes(path, 1 << 20);
  if (!bytes) return bytes.error();
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(*bytes);
  } catch (const nlohmann::json::parse_error& e) {
    return Error{path + ": not valid JSON: byte " + std::to_string(e.byte) + ": " + e.what()};
  } catch (const nlohmann::json::exception& e) {  // 1e400: out_of_range, not a parse_error
    return Error{path + ": not valid JSON: " + e.what()};
  }
  return analysis_params_from_json(json, path);
}

}  // namespace nadir
