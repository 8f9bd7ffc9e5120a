// One view by projection (see raster_view.h): per band of rows, the rays,
// the terrain distance per pixel, the nearer cable segments inside their
// boxes, the robot inside its box, then the reference's shading.
#include "engine/sim/raster_view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>

#include "engine/sim/cable.h"
#include "engine/sim/shading.h"

namespace nadir::sim {
namespace {

constexpr double kTMax = 1e4;       // cast_ray's default reach
constexpr double kSlack_m = 1e-6;   // bounding boxes grow by this
constexpr double kMarginPx = 1e-3;  // and their projections by this

std::mutex& pool_mutex() {
  static std::mutex m;
  return m;
}
std::vector<std::unique_ptr<RasterScratch>>& pool() {
  static std::vector<std::unique_ptr<RasterScratch>> p;
  return p;
}

}  // namespace

ScratchLease::ScratchLease() {
  std::lock_guard<std::mutex> lock(pool_mutex());
  if (pool().empty()) {
    scratch_ = std::make_unique<RasterScratch>();
  } else {
    scratch_ = std::move(pool().back());
    pool().pop_back();
  }
}

ScratchLease::~ScratchLease() {
  std::lock_guard<std::mutex> lock(pool_mutex());
  pool().push_back(std::move(scratch_));
}

template <typename Points>
RasterView::ScreenBox RasterView::project_box(const Points& corners) const {
  const Eigen::Matrix3d cam_from_world = pose_.world_from_camera.transpose();
  ScreenBox full{0, camera_.width_px - 1, 0, camera_.height_px - 1};
  double u_lo = std::numeric_limits<double>::infinity(), u_hi = -u_lo, v_lo = u_lo, v_hi = -u_lo;
  for (const Eigen::Vector3d& c : corners) {
    const Eigen::Vector3d p = cam_from_world * (c - pose_.position_m);
    if (!(p.z() > 1e-6)) return full;  // reaches behind the camera: test every pixel
    const double u = camera_.cx_px + camera_.f_px * p.x() / p.z();
    const double v = camera_.cy_px + camera_.f_px * p.y() / p.z();
    u_lo = std::min(u_lo, u);
    u_hi = std::max(u_hi, u);
    v_lo = std::min(v_lo, v);
    v_hi = std::max(v_hi, v);
  }
  ScreenBox b;
  b.c0 = int(std::max(0.0, std::ceil(u_lo - kMarginPx)));
  b.c1 = int(std::min(camera_.width_px - 1.0, std::floor(u_hi + kMarginPx)));
  b.r0 = int(std::max(0.0, std::ceil(v_lo - kMarginPx)));
  b.r1 = int(std::min(camera_.height_px - 1.0, std::floor(v_hi + kMarginPx)));
  if (b.r0 > b.r1) b.c1 = b.c0 - 1;
  return b;
}

RasterView::RasterView(const World& world, const ShadowCaster& shadows, const Pinhole& camera,
                       const CameraPose& pose)
    : world_(world),
      shadows_(shadows),
      camera_(camera),
      pose_(pose),
      sun_(sun_direction(world.spec.lighting)) {
  // A capsule lies inside the box around its axis grown by its radius.
  for (size_t k = 0; k < world.cables.size(); ++k) {
    const Cable& c = world.cables[k];
    const double r = c.radius_m() + kSlack_m;
    for (size_t s = 0; s + 1 < c.axis().size(); ++s) {
      const Eigen::Vector3d lo = c.axis()[s].cwiseMin(c.axis()[s + 1]).array() - r;
      const Eigen::Vector3d hi = c.axis()[s].cwiseMax(c.axis()[s + 1]).array() + r;
      std::array<Eigen::Vector3d, 8> corners;
      for (int q = 0; q < 8; ++q)
        corners[size_t(q)] = Eigen::Vector3d(q & 1 ? hi.x() : lo.x(), q & 2 ? hi.y() : lo.y(),
                                             q & 4 ? hi.z() : lo.z());
      const ScreenBox b = project_box(corners);
      if (b.c0 <= b.c1) segments_.push_back({int(k), int(s), b});
    }
  }
  if (world.robot.state() != RobotState::kStowed) {
    std::array<Eigen::Vector3d, 8> corners = world.robot.box_corners_world();
    // Grow it a little about its centre against rounding.
    Eigen::Vector3d mid = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& c : corners) mid += c / 8.0;
    for (Eigen::Vector3d& c : corners) c += (c - mid).normalized() * kSlack_m;
    robot_box_ = project_box(corners);
  }
}

// Cable segments nearer than what each pixel sees so far, in the
// reference's order (cable, then along the axis).
void RasterView::cable_hits(RasterScratch& s) const {
  const RayBand& rays = s.rays;
  const int last = rays.row0 + rays.rows - 1;
  for (const SegmentBox& sb : segments_) {
    const int q0 = std::max(sb.box.r0, rays.row0), q1 = std::min(sb.box.r1, last);
    if (q0 > q1) continue;
    const Cable& c = world_.cables[size_t(sb.cable)];
    const Eigen::Vector3d &a = c.axis()[size_t(sb.segment)], &b = c.axis()[size_t(sb.segment) + 1];
    for (int row = q0; row <= q1; ++row)
      for (int col = sb.box.c0; col <= sb.box.c1; ++col) {
        const size_t p = size_t(row - rays.row0) * rays.cols + col;
        const Eigen::Vector3d d(rays.dx[p], rays.dy[p], rays.dz[p]);
        double t;
        if (intersect_capsule(rays.origin, d, a, b, c.radius_m(), s.t_best[p], &t)) {
          s.t_best[p] = t;
          s.kind[p] = std::uint8_t(HitKind::kCable);
          s.index[p] = sb.cable;
          s.segment[p] = sb.segment;
        }
      }
  }
}

// The robot, last of the reference's objects, inside its box.
void RasterView::robot_hits(RasterScratch& s) const {
  const RayBand& rays = s.rays;
  const int q0 = std::max(robot_box_.r0, rays.row0);
  const int q1 = std::min(robot_box_.r1, rays.row0 + rays.rows - 1);
  for (int row = q0; row <= q1; ++row)
    for (int col = robot_box_.c0; col <= robot_box_.c1; ++col) {
      const size_t p = size_t(row - rays.row0) * rays.cols + col;
      const Eigen::Vector3d d(rays.dx[p], rays.dy[p], rays.dz[p]);
      double t;
      Eigen::Vector3d normal;
      if (world_.robot.intersect(rays.origin, d, s.t_best[p], &t, &normal, &s.albedo[p])) {
        s.t_best[p] = t;
        s.kind[p] = std::uint8_t(HitKind::kRobot);
        s.normal[p] = normal;
      }
    }
}

// The surface point, normal and albedo of each pixel's hit, and its
// Lambert factor before shadows; the terrain's as one batch.
void RasterView::surfaces(RasterScratch& s) const {
  const RayBand& rays = s.rays;
  const Eigen::Vector3d& o = rays.origin;
  const Terrain* terrain = world_.terrain.get();
  s.on_terrain.clear();
  for (size_t p = 0; p < size_t(rays.size()); ++p) {
    const HitKind kind = HitKind(s.kind[p]);
    if (kind == HitKind::kNone) continue;
    const Eigen::Vector3d d(rays.dx[p], rays.dy[p], rays.dz[p]);
    const Eigen::Vector3d point = o + s.t_best[p] * d;
    s.point[p] = point;
    if (kind == HitKind::kTerrain) {
      s.on_terrain.push_back(int(p));
    } else if (kind == HitKind::kCable) {
      const Cable& c = world_.cables[size_t(s.index[p])];
      s.normal[p] = c.normal_at(s.segment[p], point);
      s.albedo[p] = c.spec().albedo;
    }
  }
  if (!s.on_terrain.empty()) {
    Terrain::SurfaceBatch& b = s.surface;
    b.resize(s.on_terrain.size());
    for (size_t k = 0; k < s.on_terrain.size(); ++k) {
      const Eigen::Vector3d& q = s.point[size_t(s.on_terrain[k])];
      b.x_m[k] = q.x();
      b.y_m[k] = q.y();
    }
    terrain->surfaces(b);
    for (size_t k = 0; k < s.on_terrain.size(); ++k) {
      const size_t p = size_t(s.on_terrain[k]);
      s.normal[p] = Eigen::Vector3d(b.nx[k], b.ny[k], b.nz[k]);
      s.albedo[p] = b.albedo[k];
    }
  }
  for (size_t p = 0; p < size_t(rays.size()); ++p)
    if (s.kind[p] != std::uint8_t(HitKind::kNone))
      s.lambert[p] = std::max(0.0, s.normal[p].dot(sun_));
}

void RasterView::radiance_rows(int row0, int rows, RasterScratch& s, cv::Vec3f* out) const {
  s.rays.fill(camera_, pose_, row0, rows);
  const size_t n = size_t(s.rays.size());
  s.t_terrain.resize(n);
  s.t_best.resize(n);
  s.kind.resize(n);
  s.index.resize(n);
  s.segment.resize(n);
  s.point.resize(n);
  s.normal.resize(n);
  s.albedo.resize(n);
  s.lambert.resize(n);
  if (world_.terrain) {
    terrain_hits(*world_.terrain, camera_, pose_, s.rays, kTMax, s.terrain, s.t_terrain.data());
  } else {
    std::fill(s.t_terrain.begin(), s.t_terrain.end(), std::numeric_limits<double>::infinity());
  }
  for (size_t p = 0; p < n; ++p) {
    const bool ground = s.t_terrain[p] <= kTMax;
    s.t_best[p] = ground ? s.t_terrain[p] : kTMax;
    s.kind[p] = std::uint8_t(ground ? HitKind::kTerrain : HitKind::kNone);
  }
  cable_hits(s);
  robot_hits(s);
  surfaces(s);
  const LightingSpec& l = world_.spec.lighting;
  if (l.shadows)
    for (size_t p = 0; p < n; ++p)
      if (s.kind[p] != std::uint8_t(HitKind::kNone) && s.lambert[p] > 0 &&
          shadows_.in_shadow(shadow_origin(s.point[p], s.normal[p]), HitKind(s.kind[p])))
        s.lambert[p] = 0;
  for (size_t p = 0; p < n; ++p)
    out[p] = s.kind[p] == std::uint8_t(HitKind::kNone) ? sky_radiance()
                                                       : lit_radiance(s.albedo[p], s.lambert[p], l);
}

}  // namespace nadir::sim
