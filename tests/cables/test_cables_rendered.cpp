// Cable detector on rendered stereo pairs of the default rig (the simulator
// and the mission's matcher, seeded): a cable near the baseline, four cables
// in one view, and ground-only scenes with no cable (issue 11).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/cables/cable_detector.h"
#include "engine/experiments/cable_angle_experiment.h"
#include "engine/sim/frames.h"
#include "engine/sim/renderer.h"
#include "engine/sim/world.h"
#include "engine/stereo/stereo_calibration.h"
#include "engine/stereo/stereo_pipeline.h"
#include "engine/stereo/stereo_settings.h"

namespace nadir {
namespace {

double orientation_error_deg(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

std::string describe(const CableDetection& d) {
  std::string s = "edges=" + std::to_string(d.edge_pixels) + " cables:";
  for (const Cable& c : d.cables)
    s += " [" + std::to_string(c.orientation_deg) + " deg, " + std::to_string(c.votes) + "]";
  s += " candidates:";
  for (const CableCandidate& c : d.candidates)
    s += " [" + std::to_string(c.orientation_deg) + " deg, " + std::to_string(c.votes) +
         " votes, verdict " + std::to_string(int(c.verdict)) + "]";
  return s;
}

// The mission's matcher on a rendered pair of the scene, then the detector.
CableDetection detect_rendered(const sim::SceneSpec& spec) {
  auto world = sim::World::build(spec);
  EXPECT_TRUE(bool(world));
  if (!world) return {};
  const sim::StereoRigSpec& rig = world->spec.stereo;
  const StereoCalibration calib =
      make_ideal_stereo_rig(rig.width_px, rig.height_px, rig.hfov_deg, rig.baseline_m);
  const StereoPipeline pipeline(calib, mission_stereo_params(calib, spec.uav.altitude_m, {}));
  sim::RenderOptions render;
  render.threads = 2;
  const sim::StereoFrame frame = sim::render_stereo(*world, render);
  auto cloud = pipeline.compute(frame.left, frame.right);
  EXPECT_TRUE(bool(cloud));
  return cloud ? detect_cables(*cloud, CableParams{}) : CableDetection{};
}

// 12 deg from the baseline on both sides (12 and 168 deg), 0.9 m above the
// ground 2.5 m below the rig: inside the old detector's blind cone (found
// from 22.5 deg at this height), where the ground beside the cable that the
// right camera cannot see left its ground-side edge a hole.
TEST(CablesRendered, NearBaselineCableIsFound) {
  CableAngleOptions o;
  o.angles_deg = {12};
  o.heights_m = {0.9};
  o.seeds = {1, 2};  // odd seeds mirror the angle: 168 and 12 deg
  o.stereo_truth = false;
  const CableAngleResult r = run_cable_angle_experiment(o);
  ASSERT_EQ(r.runs.size(), 2u);
  for (const CableAngleRun& run : r.runs) {
    EXPECT_TRUE(run.found) << "orientation " << run.orientation_deg << ": "
                           << miss_reason_name(run.reason) << ", votes " << run.best_votes_near
                           << ", pair " << run.pair_fraction;
    EXPECT_EQ(run.false_cables, 0) << "orientation " << run.orientation_deg;
  }
}

// Four elevated cables in one view, of different heights and angles (one of
// them 15 deg from the baseline): all four reported, the strongest as the
// primary, the others as secondaries, none twice.
TEST(CablesRendered, FourCablesInOneViewAreAllReported) {
  sim::SceneSpec spec;
  spec.name = "four cables";
  spec.seed = 5;
  spec.terrain.size_m = {6, 6};
  spec.terrain.noise_amplitude_m = 0.006;
  spec.uav.altitude_m = 2.5;
  spec.uav.sway_enabled = false;
  struct Placed {
    double orientation_deg, height_m, x_m, y_m;
  };
  const Placed placed[] = {
      {15, 0.9, 0.0, 0.35}, {60, 1.1, -0.3, 0.0}, {100, 0.7, 0.35, 0.0}, {145, 1.0, 0.0, -0.3}};
  for (const Placed& p : placed) {
    sim::CableSpec c;
    c.center_m = {p.x_m, p.y_m};
    c.bearing_deg = sim::bearing_of_orientation_deg(p.orientation_deg, 0.0);
    c.height_m = p.height_m;
    c.sag_m = 0.02;
    spec.cables.push_back(c);
  }
  const CableDetection d = detect_rendered(spec);
  ASSERT_EQ(d.cables.size(), 4u) << describe(d);
  for (const Placed& p : placed) {
    int hits = 0;
    for (const Cable& c : d.cables)
      hits += orientation_error_deg(c.orientation_deg, p.orientation_deg) <= 5;
    EXPECT_EQ(hits, 1) << p.orientation_deg << " deg: " << describe(d);
  }
  EXPECT_EQ(d.cables[0].cls, CableClass::Primary);
  for (std::size_t k = 1; k < d.cables.size(); ++k)
    EXPECT_EQ(d.cables[k].cls, CableClass::Secondary);
}

// Ground-only scenes, both mission yaws, several seeds: no cable (a cable on
// the ground is no hazard to report; pallets, blocks and ditches are no
// cables).
void expect_no_cable(const std::string& scene) {
  const std::vector<GroundOnlyRun> runs = run_ground_only_scenes({scene}, {3, 104}, CableParams{});
  ASSERT_EQ(runs.size(), 4u);
  for (const GroundOnlyRun& r : runs) {
    EXPECT_TRUE(r.ok) << scene << " seed " << r.seed;
    EXPECT_EQ(r.cables, 0) << scene << " seed " << r.seed << " yaw " << r.yaw_deg;
  }
}

TEST(CablesRendered, FlatGroundHasNoCable) { expect_no_cable("flat_no_cables"); }
TEST(CablesRendered, GroundLyingCableIsNotReported) { expect_no_cable("ground_cable"); }
TEST(CablesRendered, PalletSiteHasNoCable) { expect_no_cable("pallet_site"); }

}  // namespace
}  // namespace nadir
