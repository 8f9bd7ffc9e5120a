// Per-pixel stereo truth from the simulator's ray caster, and the scores of a
// matched cloud against it.
#include "engine/experiments/stereo_truth.h"

#include <cmath>
#include <limits>

namespace nadir {
namespace {

// A point the right camera sees is hit again, from the right camera, at the
// same distance: within this much (m) it is the same point, not an occluder.
constexpr double kSameHitM = 0.005;
// A matched ground point this far from the true depth is a blunder.
constexpr double kGrossM = 0.05;
// A cable point must lie this close to the cable's true depth.
constexpr double kCableToleranceM = 0.05;

TruthKind kind_of(sim::HitKind k) {
  switch (k) {
    case sim::HitKind::kTerrain:
      return TruthKind::kGround;
    case sim::HitKind::kCable:
      return TruthKind::kCable;
    case sim::HitKind::kRobot:
      return TruthKind::kRobot;
    case sim::HitKind::kNone:
      break;
  }
  return TruthKind::kNone;
}

bool right_sees(const sim::World& world, const sim::StereoFrame& f, const Eigen::Vector3d& p) {
  const Eigen::Vector3d in_cam =
      f.right_pose.world_from_camera.transpose() * (p - f.right_pose.position_m);
  if (in_cam.z() <= 0 || !f.camera.inside(f.camera.project(in_cam))) return false;
  const Eigen::Vector3d to_p = p - f.right_pose.position_m;
  const double dist = to_p.norm();
  const sim::RayHit hit = sim::cast_ray(world, f.right_pose.position_m, to_p / dist, dist + 1.0);
  return hit.kind != sim::HitKind::kNone && std::abs(hit.t - dist) < kSameHitM;
}

}  // namespace

StereoTruth render_stereo_truth(const sim::World& world, const sim::StereoFrame& f, int step_px) {
  StereoTruth t;
  t.step_px = std::max(1, step_px);
  const int rows = (f.camera.height_px + t.step_px - 1) / t.step_px;
  const int cols = (f.camera.width_px + t.step_px - 1) / t.step_px;
  t.depth_m = cv::Mat(rows, cols, CV_32F, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  t.kind = cv::Mat::zeros(rows, cols, CV_8U);
  t.right_visible = cv::Mat::zeros(rows, cols, CV_8U);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const Eigen::Vector3d ray = f.camera.ray(c * t.step_px, r * t.step_px);
      const Eigen::Vector3d dir = (f.left_pose.world_from_camera * ray).normalized();
      const sim::RayHit hit = sim::cast_ray(world, f.left_pose.position_m, dir);
      if (hit.kind == sim::HitKind::kNone) continue;
      t.depth_m.at<float>(r, c) = float(hit.t / ray.norm());
      t.kind.at<std::uint8_t>(r, c) = std::uint8_t(kind_of(hit.kind));
      t.right_visible.at<std::uint8_t>(r, c) = right_sees(world, f, hit.point);
    }
  return t;
}

StereoTruthScores& StereoTruthScores::operator+=(const StereoTruthScores& o) {
  ground += o.ground;
  ground_matchable += o.ground_matchable;
  ground_matched += o.ground_matched;
  ground_matchable_matched += o.ground_matchable_matched;
  band_ground_matchable_matched += o.band_ground_matchable_matched;
  band_ground_gross += o.band_ground_gross;
  band_ground += o.band_ground;
  band_ground_matchable += o.band_ground_matchable;
  band_ground_matched += o.band_ground_matched;
  ground_bad1 += o.ground_bad1;
  ground_gross += o.ground_gross;
  ground_abs_dz_m += o.ground_abs_dz_m;
  cable_matchable += o.cable_matchable;
  cable_ok += o.cable_ok;
  band_cable_matchable += o.band_cable_matchable;
  band_cable_ok += o.band_cable_ok;
  return *this;
}

StereoTruthScores score_against_truth(const PointCloud& cloud, const StereoTruth& truth,
                                      double f_px, double baseline_m, int band_end_col) {
  // The cloud's depth and disparity at each pixel (organised: row, col).
  cv::Mat z(cloud.height, cloud.width, CV_32F, cv::Scalar(0));
  cv::Mat d(cloud.height, cloud.width, CV_32F, cv::Scalar(0));
  for (const CloudPoint& p : cloud.points) {
    z.at<float>(p.row, p.col) = p.z_m;
    d.at<float>(p.row, p.col) = p.disparity_px;
  }
  StereoTruthScores s;
  const double fb = f_px * baseline_m;
  for (int r = 0; r < truth.kind.rows; ++r)
    for (int c = 0; c < truth.kind.cols; ++c) {
      const int row = r * truth.step_px, col = c * truth.step_px;
      if (row >= cloud.height || col >= cloud.width) continue;
      const auto kind = TruthKind(truth.kind.at<std::uint8_t>(r, c));
      const bool visible = truth.right_visible.at<std::uint8_t>(r, c);
      const bool band = col < band_end_col;
      const double true_z = truth.depth_m.at<float>(r, c);
      const double est_z = z.at<float>(row, col);
      const bool matched = est_z > 0;
      const double dz = std::abs(est_z - true_z);
      if (kind == TruthKind::kGround) {
        ++s.ground;
        s.ground_matchable += visible;
        s.band_ground += band;
        s.band_ground_matchable += band && visible;
        if (!matched) continue;
        ++s.ground_matched;
        s.ground_matchable_matched += visible;
        s.band_ground_matched += band;
        s.band_ground_matchable_matched += band && visible;
        s.ground_abs_dz_m += dz;
        s.ground_gross += dz > kGrossM;
        s.band_ground_gross += band && dz > kGrossM;
        s.ground_bad1 += std::abs(d.at<float>(row, col) - fb / true_z) > 1.0;
      } else if (kind == TruthKind::kCable && visible) {
        ++s.cable_matchable;
        s.band_cable_matchable += band;
        const bool ok = matched && dz < kCableToleranceM;
        s.cable_ok += ok;
        s.band_cable_ok += band && ok;
      }
    }
  return s;
}

}  // namespace nadir
