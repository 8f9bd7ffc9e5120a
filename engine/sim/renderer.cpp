// Rendering entry points: the stereo pair, the nadir frame (with its motion
// blur), any view; each by the projected-cell renderer band by band, or by
// the reference ray caster row by row. Both end in the same sensor model.
#include "engine/sim/renderer.h"

#include <algorithm>
#include <optional>
#include <thread>
#include <vector>

#include "engine/sim/noise.h"
#include "engine/sim/raster_view.h"
#include "engine/sim/sensor.h"
#include "engine/sim/shading.h"

namespace nadir::sim {
namespace {

// Rows per band of the projected-cell renderer: its scratch stays in cache,
// and bands are the unit of work split between threads.
constexpr int kBandRows = 16;

SensorNoise sensor_noise(const World& w, const RenderOptions& o, std::uint32_t camera_id) {
  return {w.spec.lighting.noise_sigma_dn, o.noise, hash3(w.spec.seed, o.frame, camera_id)};
}

// Calls work(item, scratch) for items [0, count) on `threads` threads (the
// caller's among them), item k on thread k mod threads.
template <typename Work>
void run_split(int count, int threads, Work&& work) {
  threads = std::clamp(threads, 1, std::max(1, std::min(16, count)));
  auto worker = [&](int first) {
    ScratchLease lease;
    for (int k = first; k < count; k += threads) work(k, lease.get());
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(worker, k);
  worker(0);
  for (std::thread& t : pool) t.join();
}

// The reference: radiance of the whole image by one ray per pixel.
cv::Mat ray_cast_radiance(const World& world, const Pinhole& cam, const CameraPose& pose,
                          int threads) {
  cv::Mat out(cam.height_px, cam.width_px, CV_32FC3);
  threads = std::clamp(threads, 1, 16);
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k) {
    const int r0 = cam.height_px * k / threads, r1 = cam.height_px * (k + 1) / threads;
    pool.emplace_back([&, r0, r1] { ray_cast_radiance_rows(world, cam, pose, r0, r1, out); });
  }
  for (std::thread& t : pool) t.join();
  return out;
}

// The reference's exposure: the mean of the sub-frame radiances.
cv::Mat ray_cast_image(const World& world, const Pinhole& cam, const std::vector<CameraPose>& poses,
                       int threads, const SensorNoise& noise) {
  cv::Mat radiance;
  if (poses.size() == 1) {
    radiance = ray_cast_radiance(world, cam, poses[0], threads);
  } else {
    radiance = cv::Mat::zeros(cam.height_px, cam.width_px, CV_32FC3);
    for (const CameraPose& p : poses) radiance += ray_cast_radiance(world, cam, p, threads);
    radiance *= 1.0 / double(poses.size());
  }
  return radiance_to_bgr8(radiance, noise);
}

// The same by projection, band by band: each band's sub-frames are summed
// and sent through the sensor while still in cache.
cv::Mat raster_image(const World& world, const ShadowCaster& shadows, const Pinhole& cam,
                     const std::vector<CameraPose>& poses, int threads, const SensorNoise& noise) {
  std::vector<RasterView> views;
  for (const CameraPose& p : poses) views.emplace_back(world, shadows, cam, p);
  cv::Mat out(cam.height_px, cam.width_px, CV_8UC3);
  const int width = cam.width_px, bands = (cam.height_px + kBandRows - 1) / kBandRows;
  const float scale = float(1.0 / double(poses.size()));  // what Mat *= double applies
  run_split(bands, threads, [&](int band, RasterScratch& s) {
    const int row0 = band * kBandRows, rows = std::min(kBandRows, cam.height_px - row0);
    const size_t n = size_t(rows) * width;
    s.radiance.resize(n);
    if (views.size() == 1) {
      views[0].radiance_rows(row0, rows, s, s.radiance.data());
    } else {
      s.sum.assign(n, cv::Vec3f(0, 0, 0));
      for (const RasterView& v : views) {
        v.radiance_rows(row0, rows, s, s.radiance.data());
        for (size_t p = 0; p < n; ++p) s.sum[p] += s.radiance[p];
      }
      for (size_t p = 0; p < n; ++p) s.radiance[p] = s.sum[p] * scale;
    }
    for (int r = 0; r < rows; ++r)
      radiance_row_to_bgr8(s.radiance.data() + size_t(r) * width, row0 + r, width, noise,
                           out.ptr<cv::Vec3b>(row0 + r));
  });
  return out;
}

// shadows: built once for all the views of a capture (null: build one).
cv::Mat render_image(const World& world, const Pinhole& cam, const std::vector<CameraPose>& poses,
                     const RenderOptions& options, std::uint32_t camera_id,
                     const ShadowCaster* shadows = nullptr) {
  const SensorNoise noise = sensor_noise(world, options, camera_id);
  if (options.path == RenderPath::kRayCast)
    return ray_cast_image(world, cam, poses, options.threads, noise);
  if (shadows) return raster_image(world, *shadows, cam, poses, options.threads, noise);
  const ShadowCaster own(world, sun_direction(world.spec.lighting));
  return raster_image(world, own, cam, poses, options.threads, noise);
}

}  // namespace

Pinhole stereo_pinhole(const SceneSpec& s) {
  return pinhole_from_hfov(s.stereo.width_px, s.stereo.height_px, s.stereo.hfov_deg);
}

Pinhole nadir_pinhole(const SceneSpec& s) {
  return pinhole_from_hfov(s.nadir.width_px, s.nadir.height_px, s.nadir.hfov_deg);
}

cv::Mat render_view(const World& world, const Pinhole& camera, const CameraPose& pose,
                    const RenderOptions& options, std::uint32_t camera_id) {
  return render_image(world, camera, {pose}, options, camera_id);
}

StereoFrame render_stereo(const World& world, const RenderOptions& options) {
  StereoFrame f;
  f.uav_pose = world.uav.pose();
  f.camera = stereo_pinhole(world.spec);
  f.left_pose = stereo_left_pose(f.uav_pose, world.spec.stereo.baseline_m);
  f.right_pose = stereo_right_pose(f.uav_pose, world.spec.stereo.baseline_m);
  std::optional<ShadowCaster> shadows;
  if (options.path == RenderPath::kRaster)
    shadows.emplace(world, sun_direction(world.spec.lighting));
  const ShadowCaster* shared = shadows ? &*shadows : nullptr;
  f.left = render_image(world, f.camera, {f.left_pose}, options, 1, shared);
  f.right = render_image(world, f.camera, {f.right_pose}, options, 2, shared);
  return f;
}

NadirFrame render_nadir(const World& world, const RenderOptions& options) {
  NadirFrame f;
  f.uav_pose = world.uav.pose();
  f.camera = nadir_pinhole(world.spec);
  f.pose = nadir_camera_pose(f.uav_pose);
  const NadirCameraSpec& n = world.spec.nadir;
  const bool blur = world.uav.spec().vibration_enabled && n.blur_samples > 1 && n.exposure_ms > 0;
  std::vector<CameraPose> poses;
  if (!blur) {
    poses.push_back(f.pose);
  } else {
    for (int k = 0; k < n.blur_samples; ++k) {
      const double dt = (double(k) / (n.blur_samples - 1) - 0.5) * n.exposure_ms * 1e-3;
      poses.push_back(nadir_camera_pose(world.uav.pose_at_offset(dt)));
    }
  }
  f.image = render_image(world, f.camera, poses, options, 3);
  return f;
}

}  // namespace nadir::sim
