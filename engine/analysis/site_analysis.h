// analyze_cloud: the whole deployment-site analysis of one capture — planes,
// traversability, cables and the recommended site — with its timings, and
// the workspace that keeps its scratch memory from capture to capture.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/analysis/analysis_params.h"
#include "engine/analysis/cable_ground.h"
#include "engine/cables/cable_detector.h"
#include "engine/cloud/point_cloud.h"
#include "engine/terrain/plane_grid.h"
#include "engine/terrain/site.h"
#include "engine/terrain/site_scratch.h"
#include "engine/terrain/traversability.h"

namespace nadir {

// Stage times of one analysis. total_ms spans exactly the stages in
// kAnalysisTotalCovers (not loading the cloud, not writing results).
struct AnalysisTimings {
  double planes_ms = 0;
  double cables_ms = 0;
  double traversability_ms = 0;  // graph and regions
  double site_ms = 0;            // cable hazards and the site choice
  double total_ms = 0;           // wall clock
  double total_cpu_ms = 0;       // the same span in the analysing thread's CPU time
};
inline constexpr const char* kAnalysisTotalCovers[] = {"planes", "cables", "traversability",
                                                       "site"};

// Raised whenever analyze_cloud may give another result for the same cloud
// and parameters (2: cable points left out of the planes, cables located by
// their own points; 3: cables near the baseline, occlusion holes filled as
// ground, up to 4 cables a view; 4: a cable's hazards are its fitted line
// across the whole view). An archive's stored analysis is checked against a
// re-analysis only when it was made by this version.
inline constexpr int kAnalysisVersion = 4;

struct SiteAnalysis {
  PlaneGrid grid;
  Traversability traversability;
  CableDetection cables;
  // Points of the cables themselves (cable_points.h), left out of the grid's
  // planes; 0 when no cable was detected.
  int cable_points = 0;
  // Where each cable is over the ground (cable_ground.h), one per
  // cables.cables entry: the site's hazards, the other view's markers.
  std::vector<CableGround> cable_grounds;
  SiteRecommendation site;
  AnalysisTimings timings;
};

// Every scratch buffer of the analysis. Fresh memory is what an analysis
// costs most (a first-touched page costs more than the arithmetic on it), so
// whoever analyses capture after capture — the mission, the console, a
// benchmark — keeps one workspace and passes it to every call. A workspace
// serves one analysis at a time; results never depend on what it held.
struct AnalysisWorkspace {
  PlaneGridScratch planes;
  TraversabilityScratch traversability;
  CableScratch cables;
  std::vector<std::uint8_t> cable_points;  // one flag per point: a cable's own
  SiteScratch site;
};

// The points the ground's planes were fitted to: a cloud, less the points
// flagged in `skip` (one flag per point) when there is one.
struct GroundPoints {
  const PointCloud& cloud;
  const std::vector<std::uint8_t>* skip = nullptr;
};

// The stages after the planes, on result.grid: traversability, then the
// site clear of result.cable_grounds, its footprint judged on `ground`
// (timed into result.timings).
void judge_ground(SiteAnalysis& result, const GroundPoints& ground, const TerrainParams& terrain,
                  const SiteParams& site, AnalysisWorkspace& ws);

// With workspace == nullptr the call uses a workspace of its own (fresh memory).
SiteAnalysis analyze_cloud(const PointCloud& cloud, const AnalysisParams& params,
                           AnalysisWorkspace* workspace = nullptr);

}  // namespace nadir
