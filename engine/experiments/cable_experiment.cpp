// Runs the cable cases on the simulator, the stereo pipeline and the analysis.
#include "engine/experiments/cable_experiment.h"

#include <cmath>

#include "engine/analysis/site_analysis.h"
#include "engine/sim/frames.h"
#include "engine/sim/renderer.h"
#include "engine/sim/world.h"
#include "engine/stereo/stereo_calibration.h"
#include "engine/stereo/stereo_pipeline.h"

namespace nadir {
namespace {

double orientation_distance_deg(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

sim::SceneSpec case_scene(const CableCase& c, const CableExperimentOptions& o) {
  sim::SceneSpec spec;
  spec.name = "cable-experiment " + c.id;
  spec.seed = o.seed;
  spec.terrain.size_m = {4, 4};
  spec.terrain.noise_amplitude_m = 0.004;
  spec.uav.altitude_m = o.ground_distance_m;
  spec.uav.sway_enabled = false;
  for (const ExperimentCable& cable : c.cables) {
    sim::CableSpec s;
    s.center_m = {0, 0};
    // A level camera at yaw 0 sees bearing b at orientation b + 90 (frames.h).
    s.bearing_deg = sim::bearing_of_orientation_deg(cable.orientation_deg, 0.0);
    s.height_m = cable.on_ground ? 0.0 : o.ground_distance_m - cable.distance_m;
    s.sag_m = 0.02;
    spec.cables.push_back(s);
  }
  return spec;
}

struct ViewResult {
  std::vector<Cable> cables;
  double density = 0;
};

ViewResult capture_and_detect(const sim::World& world, double nearest_m, double farthest_m) {
  const sim::SceneSpec& spec = world.spec;
  const StereoCalibration calib = make_ideal_stereo_rig(
      spec.stereo.width_px, spec.stereo.height_px, spec.stereo.hfov_deg, spec.stereo.baseline_m);
  const StereoPipeline pipeline(calib,
                                stereo_params_for_depth_range(calib, nearest_m, farthest_m));
  sim::RenderOptions render;
  render.threads = 2;
  const sim::StereoFrame frame = sim::render_stereo(world, render);
  auto cloud = pipeline.compute(frame.left, frame.right);
  if (!cloud) return {};
  ViewResult r;
  r.density = cloud->density();
  r.cables = detect_cables(*cloud, CableParams{}).cables;
  return r;
}

void score_view(const ViewResult& view, std::vector<CableOutcome>& outcomes, int view_index,
                double tolerance_deg, int& false_cables) {
  for (const Cable& found : view.cables) {
    bool matched = false;
    for (CableOutcome& o : outcomes) {
      if (o.truth.on_ground) continue;
      const double expected = view_index == 1 ? o.truth.orientation_deg : o.expected_view2_deg;
      if (orientation_distance_deg(found.orientation_deg, expected) > tolerance_deg) continue;
      (view_index == 1 ? o.found_view1 : o.found_view2) = true;
      matched = true;
    }
    false_cables += !matched;
  }
}

}  // namespace

const std::vector<CableCase>& thesis_cable_cases() {
  static const std::vector<CableCase> cases = [] {
    std::vector<CableCase> v;
    const double h1[] = {0, 25, 52, 66, 88, 109, 132, 154};
    const double h2[] = {0, 20, 47, 58, 89, 118, 135, 154};
    const char* names[] = {"0", "30", "45", "60", "90", "120", "135", "150"};
    for (int i = 0; i < 8; ++i) v.push_back({std::string(names[i]) + "_H1", {{h1[i], 1.09}}});
    for (int i = 0; i < 8; ++i) v.push_back({std::string(names[i]) + "_H2", {{h2[i], 0.74}}});
    v.push_back({"Cross_45_1", {{179, 1.09}, {50, 0.74}}});
    v.push_back({"Cross_45_2", {{86, 1.09}, {46, 0.74}}});
    v.push_back({"Cross_90_1", {{45, 1.09}, {136, 0.74}}});
    v.push_back({"Cross_90_2", {{180, 1.09}, {85, 0.74}}});
    return v;
  }();
  return cases;
}

bool CableCaseResult::any_missed() const {
  for (const CableOutcome& c : cables)
    if (!c.truth.on_ground && !c.found_view1 && !c.found_view2) return true;
  return false;
}

CableCaseResult run_cable_case(const CableCase& c, const CableExperimentOptions& o) {
  CableCaseResult result;
  result.spec = c;
  double nearest_m = o.ground_distance_m;
  for (const ExperimentCable& cable : c.cables) {
    CableOutcome out;
    out.truth = cable;
    out.expected_view2_deg =
        sim::wrap_orientation_deg(cable.orientation_deg + sim::expected_orientation_change_deg(o.yaw_change_deg));
    result.cables.push_back(out);
    if (!cable.on_ground) nearest_m = std::min(nearest_m, cable.distance_m);
  }
  auto world = sim::World::build(case_scene(c, o));
  if (!world) return result;
  const double near_m = 0.85 * nearest_m, far_m = o.ground_distance_m + 0.3;
  const ViewResult first = capture_and_detect(*world, near_m, far_m);
  world->uav.set_yaw(o.yaw_change_deg);
  const ViewResult second = capture_and_detect(*world, near_m, far_m);
  result.stereo_density_view1 = first.density;
  score_view(first, result.cables, 1, o.match_tolerance_deg, result.false_cables_view1);
  score_view(second, result.cables, 2, o.match_tolerance_deg, result.false_cables_view2);
  // The mission's comparison, with the image rotation the yaw change causes.
  CableMatchParams match;
  match.expected_rotation_deg = sim::expected_orientation_change_deg(o.yaw_change_deg);
  const CableViewComparison cmp = compare_cable_views(first.cables, second.cables, match);
  for (const HiddenCable& h : cmp.hidden) {
    const auto& seen = h.view == 1 ? first.cables : second.cables;
    const double at = seen[std::size_t(h.cable_index)].orientation_deg;
    for (CableOutcome& out : result.cables) {
      const double expected = h.view == 1 ? out.truth.orientation_deg : out.expected_view2_deg;
      if (orientation_distance_deg(at, expected) <= o.match_tolerance_deg) out.hidden_warning = true;
    }
  }
  return result;
}

}  // namespace nadir
