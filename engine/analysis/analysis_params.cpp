// JSON for AnalysisParams. Loading merges the file over the defaults and is
// strict about what it merges: an unknown key is a typo the operator must
// hear about, not a silently ignored setting.
#include "engine/analysis/analysis_params.h"

#include <nlohmann/json.hpp>

#include "engine/common/file_bytes.h"

namespace nadir {

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TerrainParams, grid_rows, grid_cols, min_points_per_cell,
                                   density_limit_base, robot_slope_limit_deg,
                                   max_normal_difference_deg, max_border_dropoff_m,
                                   compute_kurtosis)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CableParams, height_scale, height_clamp, sobel_threshold,
                                   theta_bins, rho_bins, min_votes, primary_ratio, secondary_ratio,
                                   secondary_min_rho_separation_bins, theta_subdivisions,
                                   rho_subdivisions, secondary_min_orientation_separation_deg,
                                   require_paired_edges, max_cable_width_m, min_pair_fraction,
                                   max_candidate_lines)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CableMatchParams, expected_rotation_deg, tolerance_deg)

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

// Checks `user` against the shape of `defaults` and writes the merge into it.
Status merge_checked(nlohmann::json& defaults, const nlohmann::json& user, const std::string& path,
                     const std::string& source) {
  if (!user.is_object())
    return Error{source + ": " + (path.empty() ? "top level" : path) + ": expected an object, found " +
                 type_name(user)};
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
                   (target.is_number_integer() ? " (integer)" : "") + ", found " + type_name(value)};
    target = value;
  }
  return Ok{};
}

// Values that would make the analysis meaningless or huge.
Status check_ranges(const AnalysisParams& p, const std::string& source) {
  auto bad = [&](const char* field, const char* rule) {
    return Status(Error{source + ": " + field + ": " + rule});
  };
  const TerrainParams& t = p.terrain;
  if (t.grid_rows < 1 || t.grid_rows > 480) return bad("terrain.grid_rows", "must be 1..480");
  if (t.grid_cols < 1 || t.grid_cols > 640) return bad("terrain.grid_cols", "must be 1..640");
  if (t.min_points_per_cell < 3) return bad("terrain.min_points_per_cell", "must be at least 3");
  if (!(t.density_limit_base > 0)) return bad("terrain.density_limit_base", "must be positive");
  if (!(t.robot_slope_limit_deg > 0 && t.robot_slope_limit_deg < 90))
    return bad("terrain.robot_slope_limit_deg", "must be in (0, 90)");
  if (!(t.max_border_dropoff_m > 0)) return bad("terrain.max_border_dropoff_m", "must be positive");
  const CableParams& c = p.cables;
  if (c.theta_bins < 4 || c.theta_bins > 3600) return bad("cables.theta_bins", "must be 4..3600");
  if (c.rho_bins < 4 || c.rho_bins > 10000) return bad("cables.rho_bins", "must be 4..10000");
  if (c.theta_subdivisions < 1 || c.theta_subdivisions > 64)
    return bad("cables.theta_subdivisions", "must be 1..64");
  if (c.rho_subdivisions < 1 || c.rho_subdivisions > 16)
    return bad("cables.rho_subdivisions", "must be 1..16");
  if (!(p.matching.tolerance_deg >= 0 && p.matching.tolerance_deg <= 90))
    return bad("matching.tolerance_deg", "must be 0..90");
  return Ok{};
}

}  // namespace

nlohmann::json analysis_params_to_json(const AnalysisParams& params) {
  return {{"terrain", params.terrain}, {"cables", params.cables}, {"matching", params.matching}};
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
  }
  return analysis_params_from_json(json, path);
}

}  // namespace nadir
