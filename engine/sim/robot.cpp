// Robot model: tag image from the AprilTag family, terrain settling, driving
// and ray intersection with its box.
#include "engine/sim/robot.h"

#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagStandard41h12.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "engine/sim/terrain.h"

namespace nadir::sim {

Expected<Robot> Robot::create(const RobotSpec& spec) {
  struct Family {
    const char* name;
    apriltag_family_t* (*create)();
    void (*destroy)(apriltag_family_t*);
  };
  const Family families[] = {
      {"tag36h11", tag36h11_create, tag36h11_destroy},
      {"tag25h9", tag25h9_create, tag25h9_destroy},
      {"tag16h5", tag16h5_create, tag16h5_destroy},
      {"tagStandard41h12", tagStandard41h12_create, tagStandard41h12_destroy},
  };
  const Family* fam = nullptr;
  for (const Family& f : families)
    if (spec.tag_family == f.name) fam = &f;
  if (!fam)
    return Error{"robot.tag_family: unknown family '" + spec.tag_family +
                 "' (tag36h11, tag25h9, tag16h5, tagStandard41h12)"};
  if (!(spec.tag_size_m > 0) || !(spec.size_m.minCoeff() > 0))
    return Error{"robot: size_m and tag_size_m must be positive"};
  apriltag_family_t* tf = fam->create();
  Robot r;
  r.spec_ = spec;
  if (spec.tag_id < 0 || std::uint32_t(spec.tag_id) >= tf->ncodes) {
    const std::uint32_t n = tf->ncodes;
    fam->destroy(tf);
    return Error{"robot.tag_id: " + std::to_string(spec.tag_id) + " is outside " + spec.tag_family +
                 " (0.." + std::to_string(n - 1) + ")"};
  }
  image_u8_t* im = apriltag_to_image(tf, spec.tag_id);
  r.tag_cells_ = im->width;
  r.tag_border_cells_ = tf->width_at_border;
  r.tag_bits_.resize(size_t(im->width) * im->height);
  for (int y = 0; y < im->height; ++y)
    for (int x = 0; x < im->width; ++x)
      r.tag_bits_[size_t(y) * im->width + x] = im->buf[y * im->stride + x];
  // Debian's libapriltag3 does not export image_u8_destroy; image_u8_create
  // callocs the struct and its buffer, so two frees release it.
  std::free(im->buf);
  std::free(im);
  fam->destroy(tf);
  return r;
}

void Robot::hang(const UavPose& uav, double tether_m, const Eigen::Vector2d& swing_deg) {
  state_ = RobotState::kHanging;
  pose_.heading_deg = uav.yaw_deg;
  // The line from the robot's top up to the UAV, swung by the angle's
  // magnitude towards its azimuth.
  const double swing_rad = swing_deg.norm() * M_PI / 180;
  const double azimuth_rad = std::atan2(swing_deg.y(), swing_deg.x());
  const Eigen::Vector3d up(-std::sin(swing_rad) * std::cos(azimuth_rad),
                           -std::sin(swing_rad) * std::sin(azimuth_rad), std::cos(swing_rad));
  // The nose's bearing, made square to the tilted up axis.
  const Eigen::Vector3d fwd = bearing_direction(uav.yaw_deg);
  const Eigen::Vector3d x_axis = (fwd - fwd.dot(up) * up).normalized();
  pose_.world_from_robot.col(0) = x_axis;
  pose_.world_from_robot.col(1) = up.cross(x_axis);
  pose_.world_from_robot.col(2) = up;
  pose_.base_center_m = uav.position_m - up * (tether_m + spec_.size_m.z());
  pose_.tilt_deg = swing_rad * 180 / M_PI;
  x_m_ = pose_.base_center_m.x();
  y_m_ = pose_.base_center_m.y();
}

void Robot::place(std::shared_ptr<const Terrain> terrain, double x_m, double y_m,
                  double heading_deg) {
  terrain_ = std::move(terrain);
  state_ = RobotState::kOnGround;
  x_m_ = x_m;
  y_m_ = y_m;
  pose_.heading_deg = heading_deg;
  settle();
}

void Robot::drive(double forward_m_s, double turn_deg_s, double dt_s) {
  if (state_ != RobotState::kOnGround || !terrain_) return;
  // Half the turn before and after the move: a symmetric arc step.
  pose_.heading_deg += 0.5 * turn_deg_s * dt_s;
  const Eigen::Vector3d fwd = bearing_direction(pose_.heading_deg);
  x_m_ += forward_m_s * dt_s * fwd.x();
  y_m_ += forward_m_s * dt_s * fwd.y();
  pose_.heading_deg += 0.5 * turn_deg_s * dt_s;
  pose_.heading_deg = std::fmod(std::fmod(pose_.heading_deg, 360.0) + 360.0, 360.0);
  settle();
}

void Robot::settle() {
  const Terrain& t = *terrain_;
  const Eigen::Vector3d fwd = bearing_direction(pose_.heading_deg);
  const Eigen::Vector3d left = Eigen::Vector3d::UnitZ().cross(fwd);
  const double a = 0.5 * spec_.size_m.x(), b = 0.5 * spec_.size_m.y();
  auto ground = [&](double u, double v) {
    const Eigen::Vector3d p = Eigen::Vector3d(x_m_, y_m_, 0) + u * fwd + v * left;
    return t.height_m(p.x(), p.y());
  };
  // Least-squares plane z = c + p u + q v through the four wheel contacts.
  const double fl = ground(a, b), fr = ground(a, -b), rl = ground(-a, b), rr = ground(-a, -b);
  double c = 0.25 * (fl + fr + rl + rr);
  const double p = (fl + fr - rl - rr) / (4 * a);
  const double q = (fl + rl - fr - rr) / (4 * b);
  // Lift the body where the ground under it would poke through its bottom.
  double lift = 0;
  const int n = 6;
  for (int iu = 0; iu <= n; ++iu)
    for (int iv = 0; iv <= n; ++iv) {
      const double u = -a + 2 * a * iu / n, v = -b + 2 * b * iv / n;
      lift = std::max(lift, ground(u, v) - (c + p * u + q * v));
    }
  c += lift;
  const Eigen::Vector3d up = (-(p * fwd + q * left) + Eigen::Vector3d::UnitZ()).normalized();
  // Moving one metre forward climbs p: this tangent is orthogonal to up.
  const Eigen::Vector3d x_axis = (fwd + p * Eigen::Vector3d::UnitZ()).normalized();
  pose_.world_from_robot.col(0) = x_axis;
  pose_.world_from_robot.col(1) = up.cross(x_axis);
  pose_.world_from_robot.col(2) = up;
  pose_.base_center_m = Eigen::Vector3d(x_m_, y_m_, c);
  pose_.tilt_deg = std::acos(std::clamp(up.z(), -1.0, 1.0)) * 180.0 / M_PI;
}

Eigen::Vector3d Robot::tag_center_world() const {
  return pose_.base_center_m + pose_.world_from_robot.col(2) * spec_.size_m.z();
}

std::vector<Eigen::Vector3d> Robot::tag_corners_world() const {
  // Tag image columns run along robot -y (right), rows along robot -x (back).
  const double h = 0.5 * spec_.tag_size_m;
  const Eigen::Vector3d c = tag_center_world();
  const Eigen::Vector3d col_axis = -pose_.world_from_robot.col(1);
  const Eigen::Vector3d row_axis = -pose_.world_from_robot.col(0);
  return {c - h * col_axis + h * row_axis, c + h * col_axis + h * row_axis,
          c + h * col_axis - h * row_axis, c - h * col_axis - h * row_axis};
}

std::array<Eigen::Vector3d, 8> Robot::box_corners_world() const {
  const Eigen::Matrix3d& wr = pose_.world_from_robot;
  const Eigen::Vector3d half = 0.5 * spec_.size_m;
  const Eigen::Vector3d center = pose_.base_center_m + wr.col(2) * half.z();
  std::array<Eigen::Vector3d, 8> corners;
  for (int k = 0; k < 8; ++k)
    corners[size_t(k)] = center + wr.col(0) * (k & 1 ? half.x() : -half.x()) +
                         wr.col(1) * (k & 2 ? half.y() : -half.y()) +
                         wr.col(2) * (k & 4 ? half.z() : -half.z());
  return corners;
}

bool Robot::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max,
                      double* t_hit, Eigen::Vector3d* normal, Eigen::Vector3f* albedo) const {
  if (state_ == RobotState::kStowed) return false;
  const Eigen::Matrix3d& wr = pose_.world_from_robot;
  const Eigen::Vector3d half = 0.5 * spec_.size_m;
  const Eigen::Vector3d center = pose_.base_center_m + wr.col(2) * half.z();
  const Eigen::Vector3d lo = wr.transpose() * (o - center);
  const Eigen::Vector3d ld = wr.transpose() * d;
  double t0 = 0, t1 = t_max;
  int axis = -1;
  double sign = 0;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(ld[k]) < 1e-15) {
      if (std::abs(lo[k]) > half[k]) return false;
      continue;
    }
    double ta = (-half[k] - lo[k]) / ld[k], tb = (half[k] - lo[k]) / ld[k];
    double s = -1;
    if (ta > tb) {
      std::swap(ta, tb);
      s = 1;
    }
    if (ta > t0) {
      t0 = ta;
      axis = k;
      sign = s;
    }
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  if (axis < 0 || t0 <= 0) return false;  // origin inside the box
  *t_hit = t0;
  Eigen::Vector3d ln = Eigen::Vector3d::Zero();
  ln[axis] = sign;
  if (normal) *normal = wr * ln;
  if (albedo) {
    const Eigen::Vector3d p = lo + t0 * ld;
    if (axis == 2 && sign > 0) {
      const double cell = spec_.tag_size_m / tag_border_cells_;
      const double col = -p.y() / cell + 0.5 * tag_cells_;
      const double row = -p.x() / cell + 0.5 * tag_cells_;
      float v = 0.85f;  // light top around the tag
      if (col >= 0 && row >= 0 && col < tag_cells_ && row < tag_cells_)
        v = tag_bits_[size_t(row) * tag_cells_ + size_t(col)] ? 0.88f : 0.05f;
      *albedo = Eigen::Vector3f(v, v, v);
    } else {
      *albedo = Eigen::Vector3f(0.12f, 0.16f, 0.30f);  // dark blue body
    }
  }
  return true;
}

}  // namespace nadir::sim
