// Both captures in one terrain map: the first view's points land where the
// second view saw the same ground, fill its holes and widen its area, and
// the map is analysed like a capture.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mission/fused_capture.h"
#include "mission/sim/sim_devices.h"

namespace nadir {
namespace {

struct TwoViews {
  std::shared_ptr<CaptureOutcome> first, second;
};

std::shared_ptr<CaptureOutcome> capture(SimDevices& sim, int index, const AnalysisParams& p) {
  auto c = sim.devices().stereo->capture(sim.devices().vehicle->state());
  EXPECT_TRUE(c.ok()) << (c.ok() ? "" : c.error().message);
  if (!c.ok()) return nullptr;
  auto out = std::make_shared<CaptureOutcome>();
  out->capture_index = index;
  out->capture = std::move(c).value();
  out->analysis = analyze_cloud(out->capture.cloud, p);
  return out;
}

TwoViews two_views(const std::string& scene, std::uint64_t seed, double yaw_deg = 45) {
  auto sim = SimDevices::create({scene, seed, false});
  EXPECT_TRUE(sim.ok());
  if (!sim.ok()) return {};
  VehicleLink& v = *(*sim)->devices().vehicle;
  const AnalysisParams params;
  TwoViews t;
  t.first = capture(**sim, 1, params);
  v.command_yaw(v.state().pose.yaw_deg + yaw_deg);
  for (int i = 0; i < 100; ++i) v.step(0.1);
  t.second = capture(**sim, 2, params);
  return t;
}

// The depth of the second view at a canvas pixel of the fused cloud.
std::vector<float> second_depth(const CaptureOutcome& second) {
  const PointCloud& c = second.capture.cloud;
  std::vector<float> z(std::size_t(c.width) * std::size_t(c.height), NAN);
  for (const CloudPoint& p : c.points) z[std::size_t(p.row) * std::size_t(c.width) + p.col] = p.z_m;
  return z;
}

TEST(FusedCapture, FirstViewsPointsLandOnTheSameGround) {
  const TwoViews v = two_views("flat_no_cables", 3);
  ASSERT_TRUE(v.first && v.second);
  const AnalysisParams params;
  // The first view's points alone (the second's all skipped), on the canvas.
  const PointCloud& target = v.second->capture.cloud;
  const std::vector<std::uint8_t> skip_all(target.points.size(), 1);
  const FusedCloud only_first =
      fuse_clouds(target, skip_all, v.second->analysis.grid, v.first->capture.cloud, {},
                  capture_to_capture(*v.first, *v.second), params.terrain);
  ASSERT_TRUE(only_first.fused);
  const std::vector<float> z2 = second_depth(*v.second);
  std::vector<double> dz;
  for (const CloudPoint& p : only_first.cloud.points) {
    const int row = p.row - only_first.offset_row_px, col = p.col - only_first.offset_col_px;
    if (row < 0 || col < 0 || row >= target.height || col >= target.width) continue;
    const float z = z2[std::size_t(row) * std::size_t(target.width) + std::size_t(col)];
    if (std::isfinite(z)) dz.push_back(std::abs(double(z) - p.z_m));
  }
  ASSERT_GT(dz.size(), 100000u) << "the two views overlap over most of the image";
  std::sort(dz.begin(), dz.end());
  EXPECT_LT(dz[dz.size() / 2], 0.01) << "median depth difference where both saw the ground";
  EXPECT_LT(dz[dz.size() * 9 / 10], 0.03) << "90th percentile";
}

TEST(FusedCapture, FillsTheSecondViewsHolesAndWidensItsArea) {
  const TwoViews v = two_views("mission_default", 2);
  ASSERT_TRUE(v.first && v.second);
  const auto fused = fuse_captures(*v.first, *v.second, AnalysisParams{});
  ASSERT_TRUE(fused);
  EXPECT_EQ(fused->capture_index, kFusedCaptureIndex);
  const PointCloud& c2 = v.second->capture.cloud;
  const PointCloud& f = fused->capture.cloud;
  EXPECT_GT(f.width, c2.width);
  EXPECT_GT(f.height, c2.height);
  // View 2 without its cables' own points, plus what only view 1 saw.
  const std::size_t ground2 = c2.points.size() - std::size_t(v.second->analysis.cable_points);
  EXPECT_GT(f.points.size(), ground2 * 115 / 100) << "15 % more ground than view 2 alone";
  const PlaneGrid& g = fused->analysis.grid;
  ASSERT_TRUE(g.has_camera) << "the canvas is one pinhole view";
  // The canvas's grid has view 2's cells where view 2 has them.
  const PlaneGrid& g2 = v.second->analysis.grid;
  EXPECT_NEAR(double(f.width) / g.cols, double(c2.width) / g2.cols, 1e-9);
  EXPECT_NEAR(double(f.height) / g.rows, double(c2.height) / g2.rows, 1e-9);
  EXPECT_NEAR(g.fx_px, g2.fx_px, 0.01 * g2.fx_px);
  // Both views' cables are hazards of the map; a cable both views saw is
  // one cable of the map, with both views' ground under it, and view 1's
  // line is carried across the whole map (which reaches beyond view 1).
  ASSERT_EQ(v.first->analysis.cable_grounds.size(), 2u);
  ASSERT_EQ(v.second->analysis.cable_grounds.size(), 2u);
  EXPECT_EQ(fused->analysis.cable_grounds.size(), 2u) << "the same two cables in both views";
  std::size_t below = 0;
  for (const CaptureOutcome* view : {v.first.get(), v.second.get()})
    for (const CableGround& c : view->analysis.cable_grounds) below += c.below_m.size();
  EXPECT_GT(cable_hazards(fused->analysis.cable_grounds).size(), below);
  const GroundBox map = cable_line_reach(g);
  const double r = kCableLineReachM;  // the map's cells: its reach less the margin
  for (const CableGround& c : fused->analysis.cable_grounds) {
    bool before = false, after = false;  // samples beyond the cells at both ends
    for (const GroundPoint& p : c.below_m) {
      const bool outside = p.x_m < map.x_min_m + r || p.x_m > map.x_max_m - r ||
                           p.y_m < map.y_min_m + r || p.y_m > map.y_max_m - r;
      const double s = (p.x_m - c.line.x0_m) * c.line.dir_x + (p.y_m - c.line.y0_m) * c.line.dir_y;
      before |= outside && s < 0, after |= outside && s > 0;
    }
    EXPECT_TRUE(before && after) << "across the whole map";
  }
  int valid = 0, valid2 = 0;
  for (const CellPlane& c : g.cells) valid += c.valid;
  for (const CellPlane& c : g2.cells) valid2 += c.valid;
  EXPECT_GT(valid, valid2 * 5 / 4) << "a quarter more cells with a plane";
  EXPECT_TRUE(fused->analysis.site.found) << fused->analysis.site.reason;
  EXPECT_EQ(fused->capture.left_bgr.cols, f.width);
}

TEST(FusedCapture, TransformOfAPoseWithItselfIsTheIdentity) {
  const TwoViews v = two_views("flat_no_cables", 1);
  ASSERT_TRUE(v.first);
  const LevelTransform t = capture_to_capture(*v.first, *v.first);
  const auto q = t.apply(0.3, -0.2, 1.9);
  EXPECT_NEAR(q[0], 0.3, 1e-12);
  EXPECT_NEAR(q[1], -0.2, 1e-12);
  EXPECT_NEAR(q[2], 1.9, 1e-12);
}

}  // namespace
}  // namespace nadir
