// Ray-cast renderer: per pixel the nearest surface, Lambert lighting with
// ambient and sun shadows, then exposure gain and hashed sensor noise (so the
// output does not depend on the order pixels are computed in).
#include "engine/sim/renderer.h"

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include "engine/sim/noise.h"

namespace nadir::sim {
namespace {

Eigen::Vector3d sun_direction(const LightingSpec& l) {
  const double az = l.sun_azimuth_deg * M_PI / 180.0, el = l.sun_elevation_deg * M_PI / 180.0;
  return Eigen::Vector3d(std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el));
}

bool in_shadow(const World& world, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
               const Eigen::Vector3d& sun, HitKind self) {
  const Eigen::Vector3d o = p + n * 2e-3 + Eigen::Vector3d(0, 0, 1e-3);
  double t;
  for (const Cable& c : world.cables)
    if (c.intersect(o, sun, 1e3, &t, nullptr)) return true;
  if (world.robot.intersect(o, sun, 1e3, &t, nullptr, nullptr)) return true;
  if (self != HitKind::kCable && world.terrain->intersect(o, sun, 1e3, &t)) return true;
  return false;
}

// Linear radiance (RGB, float) of rows [r0, r1).
void shade_rows(const World& world, const Pinhole& cam, const CameraPose& pose, int r0, int r1,
                cv::Mat& out) {
  const LightingSpec& l = world.spec.lighting;
  const Eigen::Vector3d sun = sun_direction(l);
  for (int r = r0; r < r1; ++r) {
    cv::Vec3f* row = out.ptr<cv::Vec3f>(r);
    for (int c = 0; c < cam.width_px; ++c) {
      const Eigen::Vector3d dir = (pose.world_from_camera * cam.ray(c, r)).normalized();
      const RayHit hit = cast_ray(world, pose.position_m, dir);
      if (hit.kind == HitKind::kNone) {
        row[c] = cv::Vec3f(0.6f, 0.7f, 0.9f);  // sky (only when looking up)
        continue;
      }
      double lambert = std::max(0.0, hit.normal.dot(sun));
      if (lambert > 0 && l.shadows && in_shadow(world, hit.point, hit.normal, sun, hit.kind))
        lambert = 0;
      const float light = float((l.ambient + l.diffuse * lambert) * l.gain);
      row[c] = cv::Vec3f(hit.albedo[0] * light, hit.albedo[1] * light, hit.albedo[2] * light);
    }
  }
}

cv::Mat render_radiance(const World& world, const Pinhole& cam, const CameraPose& pose,
                        int threads) {
  cv::Mat out(cam.height_px, cam.width_px, CV_32FC3);
  threads = std::clamp(threads, 1, 16);
  if (threads == 1) {
    shade_rows(world, cam, pose, 0, cam.height_px, out);
    return out;
  }
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k) {
    const int r0 = cam.height_px * k / threads, r1 = cam.height_px * (k + 1) / threads;
    pool.emplace_back([&, r0, r1] { shade_rows(world, cam, pose, r0, r1, out); });
  }
  for (std::thread& t : pool) t.join();
  return out;
}

// Radiance -> 8-bit BGR with approximately Gaussian noise (sum of four
// hashed uniforms) of the scene's sigma.
cv::Mat to_bgr8(const cv::Mat& radiance, double sigma_dn, bool noise, std::uint32_t seed) {
  cv::Mat out(radiance.size(), CV_8UC3);
  for (int r = 0; r < radiance.rows; ++r) {
    const cv::Vec3f* in = radiance.ptr<cv::Vec3f>(r);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(r);
    for (int c = 0; c < radiance.cols; ++c) {
      for (int k = 0; k < 3; ++k) {
        float v = 255.0f * in[c][2 - k];  // RGB -> BGR
        if (noise && sigma_dn > 0) {
          const std::uint32_t px = std::uint32_t(r * radiance.cols + c) * 3u + std::uint32_t(k);
          const std::uint32_t h1 = hash3(px, seed, 1u), h2 = hash3(px, seed, 2u);
          const float s =
              float(h1 & 0xFFFF) + float(h1 >> 16) + float(h2 & 0xFFFF) + float(h2 >> 16);
          // Sum of 4 uniforms on [0, 65536): mean 131070, std 37837.
          v += float(sigma_dn) * (s - 131070.0f) / 37837.0f;
        }
        o[c][k] = cv::saturate_cast<uchar>(v);
      }
    }
  }
  return out;
}

std::uint32_t noise_seed(const World& w, const RenderOptions& o, std::uint32_t camera_id) {
  return hash3(w.spec.seed, o.frame, camera_id);
}

}  // namespace

RayHit cast_ray(const World& world, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                double t_max) {
  RayHit hit;
  double best = t_max, t;
  if (world.terrain && world.terrain->intersect(o, d, best, &t)) {
    best = t;
    hit.kind = HitKind::kTerrain;
  }
  Eigen::Vector3d n;
  for (size_t k = 0; k < world.cables.size(); ++k) {
    if (world.cables[k].intersect(o, d, best, &t, &n)) {
      best = t;
      hit.kind = HitKind::kCable;
      hit.index = int(k);
      hit.normal = n;
    }
  }
  Eigen::Vector3f albedo;
  if (world.robot.intersect(o, d, best, &t, &n, &albedo)) {
    best = t;
    hit.kind = HitKind::kRobot;
    hit.normal = n;
    hit.albedo = albedo;
  }
  if (hit.kind == HitKind::kNone) return hit;
  hit.t = best;
  hit.point = o + best * d;
  if (hit.kind == HitKind::kTerrain) {
    hit.normal = world.terrain->normal(hit.point.x(), hit.point.y());
    hit.albedo = world.terrain->albedo(hit.point.x(), hit.point.y());
  } else if (hit.kind == HitKind::kCable) {
    hit.albedo = world.cables[size_t(hit.index)].spec().albedo;
  }
  return hit;
}

Pinhole stereo_pinhole(const SceneSpec& s) {
  return pinhole_from_hfov(s.stereo.width_px, s.stereo.height_px, s.stereo.hfov_deg);
}

Pinhole nadir_pinhole(const SceneSpec& s) {
  return pinhole_from_hfov(s.nadir.width_px, s.nadir.height_px, s.nadir.hfov_deg);
}

cv::Mat render_view(const World& world, const Pinhole& camera, const CameraPose& pose,
                    const RenderOptions& options, std::uint32_t camera_id) {
  const cv::Mat radiance = render_radiance(world, camera, pose, options.threads);
  return to_bgr8(radiance, world.spec.lighting.noise_sigma_dn, options.noise,
                 noise_seed(world, options, camera_id));
}

StereoFrame render_stereo(const World& world, const RenderOptions& options) {
  StereoFrame f;
  f.uav_pose = world.uav.pose();
  f.camera = stereo_pinhole(world.spec);
  f.left_pose = stereo_left_pose(f.uav_pose, world.spec.stereo.baseline_m);
  f.right_pose = stereo_right_pose(f.uav_pose, world.spec.stereo.baseline_m);
  f.left = render_view(world, f.camera, f.left_pose, options, 1);
  f.right = render_view(world, f.camera, f.right_pose, options, 2);
  return f;
}

NadirFrame render_nadir(const World& world, const RenderOptions& options) {
  NadirFrame f;
  f.uav_pose = world.uav.pose();
  f.camera = nadir_pinhole(world.spec);
  f.pose = nadir_camera_pose(f.uav_pose);
  const NadirCameraSpec& n = world.spec.nadir;
  const bool blur = world.uav.spec().vibration_enabled && n.blur_samples > 1 && n.exposure_ms > 0;
  cv::Mat radiance;
  if (!blur) {
    radiance = render_radiance(world, f.camera, f.pose, options.threads);
  } else {
    radiance = cv::Mat::zeros(f.camera.height_px, f.camera.width_px, CV_32FC3);
    for (int k = 0; k < n.blur_samples; ++k) {
      const double dt = (double(k) / (n.blur_samples - 1) - 0.5) * n.exposure_ms * 1e-3;
      const CameraPose p = nadir_camera_pose(world.uav.pose_at_offset(dt));
      radiance += render_radiance(world, f.camera, p, options.threads);
    }
    radiance *= 1.0 / n.blur_samples;
  }
  f.image = to_bgr8(radiance, world.spec.lighting.noise_sigma_dn, options.noise,
                    noise_seed(world, options, 3));
  return f;
}

}  // namespace nadir::sim
