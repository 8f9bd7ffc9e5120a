// AnalysisParams: every parameter of the deployment-site analysis in one
// struct, with the thesis' defaults, and its JSON form (strict: unknown keys
// and wrong types are errors, missing keys keep their defaults).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "engine/cables/cable_params.h"
#include "engine/cables/cable_views.h"
#include "engine/common/expected.h"
#include "engine/terrain/site_params.h"
#include "engine/terrain/terrain_params.h"

namespace nadir {

struct AnalysisParams {
  TerrainParams terrain;
  CableParams cables;
  CableMatchParams matching;  // cross-view cable comparison
  SiteParams site;            // what a deployment site must offer the robot
};

nlohmann::json analysis_params_to_json(const AnalysisParams& params);
// `source_name` names the input in error messages ("params.json: terrain.grid_rows: ...").
Expected<AnalysisParams> analysis_params_from_json(const nlohmann::json& json,
                                                   const std::string& source_name);
Expected<AnalysisParams> load_analysis_params(const std::string& path);

}  // namespace nadir
