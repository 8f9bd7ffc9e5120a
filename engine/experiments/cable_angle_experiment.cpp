// Runs the cable response curve and the ground-only scenes on the simulator,
// the mission's stereo matcher and the cable detector.
#include "engine/experiments/cable_angle_experiment.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "engine/cables/cable_detector.h"
#include "engine/experiments/stereo_truth.h"
#include "engine/sim/frames.h"
#include "engine/sim/renderer.h"
#include "engine/sim/scene.h"
#include "engine/sim/world.h"
#include "engine/stereo/stereo_calibration.h"
#include "engine/stereo/stereo_pipeline.h"
#include "engine/stereo/stereo_settings.h"

namespace nadir {
namespace {

// A detector peak this close in orientation is the true cable's line.
constexpr double kNearPeakDeg = 5.0;

double orientation_distance_deg(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

struct Capture {
  bool ok = false;
  CableDetection detection;
  double cable_recall = std::numeric_limits<double>::quiet_NaN();
};

// The mission's matcher on a rendered pair of the world as it stands.
Capture capture(const sim::World& world, const CableParams& params, bool with_truth) {
  Capture c;
  const sim::StereoRigSpec& rig = world.spec.stereo;
  const StereoCalibration calib =
      make_ideal_stereo_rig(rig.width_px, rig.height_px, rig.hfov_deg, rig.baseline_m);
  const StereoParams sp = mission_stereo_params(calib, world.spec.uav.altitude_m, {});
  const StereoPipeline pipeline(calib, sp);
  sim::RenderOptions render;
  render.threads = 2;
  const sim::StereoFrame frame = sim::render_stereo(world, render);
  Expected<PointCloud> cloud = pipeline.compute(frame.left, frame.right);
  if (!cloud) return c;
  c.ok = true;
  c.detection = detect_cables(*cloud, params);
  if (with_truth) {
    const StereoTruth truth = render_stereo_truth(world, frame, 2);
    const StereoTruthScores s =
        score_against_truth(*cloud, truth, calib.K1.at<double>(0, 0), rig.baseline_m,
                            sp.min_disparity_px + sp.num_disparities);
    c.cable_recall = s.cable_recall();
  }
  return c;
}

sim::SceneSpec angle_scene(double orientation_deg, double height_m, std::uint32_t seed,
                           const CableAngleOptions& o) {
  sim::SceneSpec spec;
  spec.name = "cable-angles";
  spec.seed = seed;
  spec.terrain.size_m = {6, 6};
  spec.terrain.noise_amplitude_m = 0.006;
  spec.uav.altitude_m = o.altitude_m;
  spec.uav.sway_enabled = false;
  // Position and sag from the seed, so each seed is another placement.
  std::mt19937 rng(seed * 2654435761u + 17u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double r = o.position_radius_m * std::sqrt(unit(rng));
  const double a = 2 * std::numbers::pi * unit(rng);
  sim::CableSpec cable;
  cable.center_m = {r * std::cos(a), r * std::sin(a)};
  cable.bearing_deg = sim::bearing_of_orientation_deg(orientation_deg, 0.0);
  cable.height_m = height_m;
  cable.sag_m = 0.01 + 0.05 * unit(rng);
  spec.cables.push_back(cable);
  return spec;
}

CableAngleRun run_one(double angle_deg, double height_m, std::uint32_t seed,
                      const CableAngleOptions& o) {
  CableAngleRun run;
  run.angle_deg = angle_deg;
  run.height_m = height_m;
  run.seed = seed;
  // Both sides of the baseline: odd seeds mirror the angle.
  run.orientation_deg = sim::wrap_orientation_deg(seed % 2 ? 180.0 - angle_deg : angle_deg);
  run.stereo_cable_recall = std::numeric_limits<double>::quiet_NaN();
  auto world = sim::World::build(angle_scene(run.orientation_deg, height_m, seed, o));
  if (!world) return run;
  const Capture c = capture(*world, o.params, o.stereo_truth);
  if (!c.ok) return run;
  run.stereo_cable_recall = c.cable_recall;
  const CableDetection& d = c.detection;
  run.edge_pixels = d.edge_pixels;
  run.detected = int(d.cables.size());
  for (const Cable& cable : d.cables) {
    if (orientation_distance_deg(cable.orientation_deg, run.orientation_deg) <=
        o.match_tolerance_deg)
      run.found = true;
    else
      ++run.false_cables;
  }
  const CableCandidate* near = nullptr;
  for (const CableCandidate& k : d.candidates)
    if (orientation_distance_deg(k.orientation_deg, run.orientation_deg) <= kNearPeakDeg &&
        (!near || k.votes > near->votes))
      near = &k;
  if (near) {
    run.best_votes_near = near->votes;
    run.pair_fraction = near->pair_fraction;
  }
  if (run.found)
    run.reason = CableMissReason::Found;
  else if (!near)
    run.reason = d.candidates.empty() ? CableMissReason::NoVotes : CableMissReason::NotExamined;
  else if (near->verdict == CandidateVerdict::NotRidge)
    run.reason = CableMissReason::NotRidge;
  else
    run.reason = CableMissReason::BelowRatio;
  return run;
}

}  // namespace

const char* miss_reason_name(CableMissReason r) {
  switch (r) {
    case CableMissReason::Found:
      return "found";
    case CableMissReason::NoVotes:
      return "no_votes";
    case CableMissReason::NotRidge:
      return "not_ridge";
    case CableMissReason::BelowRatio:
      return "below_ratio";
    case CableMissReason::NotExamined:
      return "not_examined";
  }
  return "?";
}

CableAngleResult run_cable_angle_experiment(const CableAngleOptions& o,
                                            const std::function<void(int, int)>& progress) {
  CableAngleResult result;
  const int n = int(o.angles_deg.size() * o.heights_m.size() * o.seeds.size());
  for (double angle : o.angles_deg)
    for (double height : o.heights_m)
      for (std::uint32_t seed : o.seeds) {
        result.runs.push_back(run_one(angle, height, seed, o));
        if (progress) progress(int(result.runs.size()), n);
      }
  return result;
}

std::vector<GroundOnlyRun> run_ground_only_scenes(const std::vector<std::string>& scenes,
                                                  const std::vector<std::uint32_t>& seeds,
                                                  const CableParams& params,
                                                  const std::function<void(int, int)>& progress) {
  std::vector<GroundOnlyRun> runs;
  const int n = int(scenes.size() * seeds.size() * 2);
  for (const std::string& name : scenes)
    for (std::uint32_t seed : seeds)
      for (double yaw : {0.0, 45.0}) {
        GroundOnlyRun run;
        run.scene = name;
        run.seed = seed;
        run.yaw_deg = yaw;
        Expected<sim::SceneSpec> spec = sim::load_scene(name);
        if (spec) {
          spec->seed = seed;
          spec->uav.yaw_deg += yaw;
          if (auto world = sim::World::build(*spec)) {
            const Capture c = capture(*world, params, false);
            run.ok = c.ok;
            run.cables = int(c.detection.cables.size());
            for (const CableCandidate& k : c.detection.candidates)
              run.best_candidate_votes = std::max(run.best_candidate_votes, k.votes);
          }
        }
        runs.push_back(run);
        if (progress) progress(int(runs.size()), n);
      }
  return runs;
}

}  // namespace nadir
