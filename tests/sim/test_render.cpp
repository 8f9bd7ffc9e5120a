// Rendering: determinism, cable ground truth, and the stereo pipeline on
// rendered pairs (flat ground depth = f*B/d; a cable along the baseline is
// not matched while a cable across it is).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "engine/sim/renderer.h"
#include "engine/sim/scene.h"
#include "engine/sim/truth.h"
#include "engine/sim/world.h"
#include "engine/stereo/stereo_calibration.h"
#include "engine/stereo/stereo_pipeline.h"

namespace nadir::sim {
namespace {

// A small site keeps world generation fast in tests.
SceneSpec small_scene(const char* name) {
  Expected<SceneSpec> s = load_scene(name);
  EXPECT_TRUE(s.ok()) << (s ? "" : s.error().message);
  SceneSpec spec = s ? *s : SceneSpec{};
  spec.terrain.size_m = {3.5, 3.5};
  spec.terrain.texel_m = 0.003;
  return spec;
}

World build(const SceneSpec& spec) {
  Expected<World> w = World::build(spec);
  EXPECT_TRUE(w.ok()) << (w ? "" : w.error().message);
  return std::move(*w);
}

TEST(Render, SameSeedSameImagesDifferentSeedDifferent) {
  SceneSpec spec = small_scene("crossing_cables");
  spec.stereo.width_px = 160;
  spec.stereo.height_px = 120;
  const World a = build(spec), b = build(spec);
  RenderOptions one, two;
  two.threads = 2;
  const StereoFrame fa = render_stereo(a, one), fb = render_stereo(b, two);
  EXPECT_EQ(cv::norm(fa.left, fb.left, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(fa.right, fb.right, cv::NORM_INF), 0.0);
  spec.seed = 2;
  const StereoFrame fc = render_stereo(build(spec), one);
  EXPECT_GT(cv::norm(fa.left, fc.left, cv::NORM_L1), 0.0);
}

TEST(Render, CableTruthMatchesScene) {
  const World w = build(small_scene("cable_parallel"));
  const Pinhole cam = stereo_pinhole(w.spec);
  const CameraPose left = stereo_left_pose(w.uav.pose(), w.spec.stereo.baseline_m);
  const std::vector<CableTruth> truth = cable_truth(w, cam, left);
  ASSERT_EQ(truth.size(), 1u);
  EXPECT_TRUE(truth[0].inside);
  EXPECT_TRUE(truth[0].elevated);
  const double o = truth[0].orientation_deg;
  EXPECT_LT(std::min(o, 180 - o), 0.5);  // parallel to the baseline
  EXPECT_NEAR(truth[0].distance_m, w.spec.uav.altitude_m - 1.0, 0.02);
  // The ray through the truth pixel hits the cable.
  const Eigen::Vector3d d =
      (left.world_from_camera * cam.ray(truth[0].nearest_px.x(), truth[0].nearest_px.y()))
          .normalized();
  EXPECT_EQ(cast_ray(w, left.position_m, d).kind, HitKind::kCable);

  const World g = build(small_scene("ground_cable"));
  const std::vector<CableTruth> gt = cable_truth(g, cam, left);
  ASSERT_EQ(gt.size(), 1u);
  EXPECT_FALSE(gt[0].elevated);
  EXPECT_NEAR(gt[0].orientation_deg, 60.0, 0.5);
}

TEST(Render, NadirSeesTagOnRobot) {
  SceneSpec spec = small_scene("flat_no_cables");
  spec.robot_placement.state = RobotState::kOnGround;
  spec.robot_placement.position_m = {0.2, -0.1};
  spec.nadir.width_px = 320;
  spec.nadir.height_px = 180;
  const World w = build(spec);
  const NadirFrame f = render_nadir(w, {});
  const Eigen::Vector2d px = f.camera.project(world_to_camera(f.pose, w.robot.tag_center_world()));
  ASSERT_TRUE(f.camera.inside(px));
  // Tag pixels are black or white, far from the brown soil.
  cv::Mat grey;
  cv::cvtColor(f.image, grey, cv::COLOR_BGR2GRAY);
  double lo, hi;
  cv::minMaxLoc(grey(cv::Rect(int(px.x()) - 8, int(px.y()) - 8, 16, 16)), &lo, &hi);
  EXPECT_LT(lo, 40);
  EXPECT_GT(hi, 170);
}

// Airframe vibration during the exposure smears the tracking camera's image.
TEST(Render, NadirIsMotionBlurredOnlyUnderVibration) {
  SceneSpec spec = small_scene("flat_no_cables");
  spec.robot_placement.state = RobotState::kOnGround;
  spec.nadir.width_px = 320;
  spec.nadir.height_px = 180;
  spec.nadir.exposure_ms = 20;
  spec.uav.vibration_amplitude_deg = 1.0;
  RenderOptions clean;
  clean.noise = false;  // sensor noise would hide the loss of detail
  auto sharpness = [&](bool vibration) {
    SceneSpec s = spec;
    s.uav.vibration_enabled = vibration;
    const World w = build(s);
    cv::Mat grey, lap;
    cv::cvtColor(render_nadir(w, clean).image, grey, cv::COLOR_BGR2GRAY);
    cv::Laplacian(grey, lap, CV_32F);
    cv::Scalar mean, sd;
    cv::meanStdDev(lap, mean, sd);
    return sd[0];
  };
  const double still = sharpness(false), shaken = sharpness(true);
  EXPECT_LT(shaken, 0.8 * still) << "still " << still << " shaken " << shaken;
  EXPECT_GT(shaken, 0.2 * still) << "blurred, not wiped out";
}

struct StereoResult {
  PointCloud cloud;
  Pinhole cam;
  CameraPose left;
};

StereoResult run_stereo(const World& w) {
  const StereoFrame f = render_stereo(w, {});
  const StereoCalibration calib =
      make_ideal_stereo_rig(w.spec.stereo.width_px, w.spec.stereo.height_px, w.spec.stereo.hfov_deg,
                            w.spec.stereo.baseline_m);
  const StereoParams params = stereo_params_for_depth_range(calib, 1.2, 2.8);
  const StereoPipeline pipeline(calib, params);
  Expected<PointCloud> cloud = pipeline.compute(f.left, f.right);
  EXPECT_TRUE(cloud.ok()) << (cloud ? "" : cloud.error().message);
  return {cloud ? *cloud : PointCloud{}, f.camera, f.left_pose};
}

TEST(Render, FlatGroundDisparityGivesAltitude) {
  const World w = build(small_scene("flat_no_cables"));
  const StereoResult r = run_stereo(w);
  EXPECT_GT(r.cloud.density(), 0.7);
  std::vector<float> z;
  int bad = 0;
  for (const CloudPoint& p : r.cloud.points) {
    z.push_back(p.z_m);
    // Per-pixel truth: depth of the surface seen through that pixel.
    const Eigen::Vector3d d = (r.left.world_from_camera * r.cam.ray(p.col, p.row)).normalized();
    const RayHit hit = cast_ray(w, r.left.position_m, d);
    const double truth_z = world_to_camera(r.left, hit.point).z();
    bad += std::abs(p.z_m - truth_z) > 0.02 * truth_z;
  }
  std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
  EXPECT_NEAR(z[z.size() / 2], w.spec.uav.altitude_m, 0.02 * w.spec.uav.altitude_m);
  EXPECT_LT(bad, int(0.02 * r.cloud.points.size()));
}

// Fraction of the cable's pixels whose stereo depth is the cable's.
double cable_match_fraction(const World& w, const StereoResult& r) {
  int cable_px = 0, matched = 0;
  std::vector<const CloudPoint*> at(size_t(r.cloud.width) * r.cloud.height, nullptr);
  for (const CloudPoint& p : r.cloud.points) at[size_t(p.row) * r.cloud.width + p.col] = &p;
  for (int row = 0; row < r.cam.height_px; ++row)
    for (int col = 200; col < r.cam.width_px; ++col) {  // away from the unmatched left band
      const Eigen::Vector3d d = (r.left.world_from_camera * r.cam.ray(col, row)).normalized();
      const RayHit hit = cast_ray(w, r.left.position_m, d);
      if (hit.kind != HitKind::kCable) continue;
      ++cable_px;
      const double truth_z = world_to_camera(r.left, hit.point).z();
      const CloudPoint* p = at[size_t(row) * r.cloud.width + col];
      matched += p && std::abs(p->z_m - truth_z) < 0.05 * truth_z;
    }
  return cable_px ? double(matched) / cable_px : -1;
}

TEST(Render, CableAlongBaselineIsNotMatchedAcrossItIs) {
  SceneSpec spec = small_scene("cable_parallel");
  const double along = cable_match_fraction(build(spec), run_stereo(build(spec)));
  spec.cables[0].bearing_deg = 0;  // north-south: across the baseline at yaw 0
  const World across_world = build(spec);
  const double across = cable_match_fraction(across_world, run_stereo(across_world));
  EXPECT_GE(along, 0.0);
  EXPECT_LT(along, 0.25) << "along " << along << " across " << across;
  EXPECT_GT(across, 0.5) << "along " << along << " across " << across;
}

}  // namespace
}  // namespace nadir::sim
