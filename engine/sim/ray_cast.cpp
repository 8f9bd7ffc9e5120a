// The reference ray caster (see ray_cast.h): the simulator's renderer as it
// was before the projected-cell renderer, kept as the definition of the
// images that renderer must reproduce.
#include "engine/sim/ray_cast.h"

#include <algorithm>

#include "engine/sim/shading.h"

namespace nadir::sim {

bool ray_cast_in_shadow(const World& world, const Eigen::Vector3d& o, const Eigen::Vector3d& sun,
                        HitKind self) {
  double t;
  for (const Cable& c : world.cables)
    if (c.intersect(o, sun, 1e3, &t, nullptr)) return true;
  if (world.robot.intersect(o, sun, 1e3, &t, nullptr, nullptr)) return true;
  if (self != HitKind::kCable && world.terrain->intersect(o, sun, 1e3, &t)) return true;
  return false;
}

void ray_cast_radiance_rows(const World& world, const Pinhole& cam, const CameraPose& pose, int r0,
                            int r1, cv::Mat& out) {
  const LightingSpec& l = world.spec.lighting;
  const Eigen::Vector3d sun = sun_direction(l);
  for (int r = r0; r < r1; ++r) {
    cv::Vec3f* row = out.ptr<cv::Vec3f>(r);
    for (int c = 0; c < cam.width_px; ++c) {
      const Eigen::Vector3d dir = (pose.world_from_camera * cam.ray(c, r)).normalized();
      const RayHit hit = cast_ray(world, pose.position_m, dir);
      if (hit.kind == HitKind::kNone) {
        row[c] = sky_radiance();
        continue;
      }
      double lambert = std::max(0.0, hit.normal.dot(sun));
      if (lambert > 0 && l.shadows &&
          ray_cast_in_shadow(world, shadow_origin(hit.point, hit.normal), sun, hit.kind))
        lambert = 0;
      row[c] = lit_radiance(hit.albedo, lambert, l);
    }
  }
}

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

}  // namespace nadir::sim
