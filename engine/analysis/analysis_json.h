// The JSON form of a site analysis, as `nadir-cli analyze --json` writes it
// and the mission archive stores it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "engine/analysis/site_analysis.h"

namespace nadir {

struct CloudSource {
  std::string path;
  std::string format;  // "thesis-ppm", "ply", "stereo"
};

nlohmann::json cable_to_json(const Cable& cable);
nlohmann::json site_analysis_to_json(const SiteAnalysis& analysis, const PointCloud& cloud,
                                     const CloudSource& source, const AnalysisParams& params);

}  // namespace nadir
