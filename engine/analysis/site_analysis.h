// analyze_cloud: the whole deployment-site analysis of one capture — planes,
// traversability, cables and the recommended site — with its timings.
#pragma once

#include "engine/analysis/analysis_params.h"
#include "engine/cables/cable_detector.h"
#include "engine/cloud/point_cloud.h"
#include "engine/terrain/plane_grid.h"
#include "engine/terrain/site.h"
#include "engine/terrain/traversability.h"

namespace nadir {

struct AnalysisTimings {
  double planes_ms = 0;
  double traversability_ms = 0;  // graph, regions and the site choice
  double cables_ms = 0;
  double total_ms = 0;
};

struct SiteAnalysis {
  PlaneGrid grid;
  Traversability traversability;
  CableDetection cables;
  SiteRecommendation site;
  AnalysisTimings timings;
};

// The ground points (camera frame) under the cables' pixels: the site keeps
// its distance from them.
std::vector<GroundPoint> cable_hazards(const PlaneGrid& grid, const std::vector<Cable>& cables);

SiteAnalysis analyze_cloud(const PointCloud& cloud, const AnalysisParams& params);

}  // namespace nadir
