// Shadow rays with a fixed sun (see shadow_caster.h). Every shortcut is a
// bound, never an approximation: a skipped test is one the reference would
// have answered "no".
#include "engine/sim/shadow_caster.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/sim/cable.h"
#include "engine/sim/patch_root.h"
#include "engine/sim/sun_sweep.h"

namespace nadir::sim {
namespace {
constexpr double kSlack_m = 1e-6;  // bounds grow by this (rounding)
constexpr int kMaxBinsPerAxis = 256;
}  // namespace

ShadowCaster::ShadowCaster(const World& world, const Eigen::Vector3d& sun)
    : world_(world), sun_(sun) {
  if (world_.terrain) grid_ = world_.terrain->grid();
  inv_cell_ = grid_.h ? 1.0 / grid_.cell_m : 0.0;
  sweep_ = sun_sweep(world_.terrain, sun_);
  build_shadow_bins();
}

void ShadowCaster::build_shadow_bins() {
  const Eigen::Vector3d across = sun_.cross(Eigen::Vector3d::UnitZ());
  e1_ = across.norm() > 1e-6 ? across.normalized() : Eigen::Vector3d::UnitX();
  e2_ = sun_.cross(e1_).normalized();
  if (world_.robot.state() != RobotState::kStowed) {
    robot_casts_ = true;
    robot_u_lo_ = robot_v_lo_ = std::numeric_limits<double>::infinity();
    robot_u_hi_ = robot_v_hi_ = -robot_u_lo_;
    for (const Eigen::Vector3d& c : world_.robot.box_corners_world()) {
      robot_u_lo_ = std::min(robot_u_lo_, c.dot(e1_) - kSlack_m);
      robot_u_hi_ = std::max(robot_u_hi_, c.dot(e1_) + kSlack_m);
      robot_v_lo_ = std::min(robot_v_lo_, c.dot(e2_) - kSlack_m);
      robot_v_hi_ = std::max(robot_v_hi_, c.dot(e2_) + kSlack_m);
    }
  }
  // Each segment's shadow is the 2-D capsule around its projected axis.
  struct Box {
    double u_lo, u_hi, v_lo, v_hi;
    SegmentRef ref;
  };
  std::vector<Box> boxes;
  for (size_t k = 0; k < world_.cables.size(); ++k) {
    const Cable& c = world_.cables[k];
    const double r = c.radius_m() + kSlack_m;
    for (size_t s = 0; s + 1 < c.axis().size(); ++s) {
      const Eigen::Vector3d &a = c.axis()[s], &b = c.axis()[s + 1];
      boxes.push_back({std::min(a.dot(e1_), b.dot(e1_)) - r,
                       std::max(a.dot(e1_), b.dot(e1_)) + r,
                       std::min(a.dot(e2_), b.dot(e2_)) - r,
                       std::max(a.dot(e2_), b.dot(e2_)) + r,
                       {int(k), int(s)}});
    }
  }
  if (boxes.empty()) return;
  double u_hi = -std::numeric_limits<double>::infinity(), v_hi = u_hi;
  u0_ = v0_ = -u_hi;
  for (const Box& b : boxes) {
    u0_ = std::min(u0_, b.u_lo);
    v0_ = std::min(v0_, b.v_lo);
    u_hi = std::max(u_hi, b.u_hi);
    v_hi = std::max(v_hi, b.v_hi);
  }
  bin_m_ = std::max({0.03, (u_hi - u0_) / kMaxBinsPerAxis, (v_hi - v0_) / kMaxBinsPerAxis});
  inv_bin_ = 1.0 / bin_m_;
  bins_u_ = int(std::floor((u_hi - u0_) / bin_m_)) + 1;
  bins_v_ = int(std::floor((v_hi - v0_) / bin_m_)) + 1;
  auto bin_range = [&](const Box& b, int* j0, int* j1, int* i0, int* i1) {
    *j0 = std::clamp(int(std::floor((b.u_lo - u0_) / bin_m_)), 0, bins_u_ - 1);
    *j1 = std::clamp(int(std::floor((b.u_hi - u0_) / bin_m_)), 0, bins_u_ - 1);
    *i0 = std::clamp(int(std::floor((b.v_lo - v0_) / bin_m_)), 0, bins_v_ - 1);
    *i1 = std::clamp(int(std::floor((b.v_hi - v0_) / bin_m_)), 0, bins_v_ - 1);
  };
  // Counting sort into CSR form, segments in (cable, segment) order per bin.
  bin_start_.assign(size_t(bins_u_) * bins_v_ + 1, 0);
  int j0, j1, i0, i1;
  for (const Box& b : boxes) {
    bin_range(b, &j0, &j1, &i0, &i1);
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) ++bin_start_[size_t(i) * bins_u_ + j + 1];
  }
  for (size_t k = 1; k < bin_start_.size(); ++k) bin_start_[k] += bin_start_[k - 1];
  entries_.resize(size_t(bin_start_.back()));
  std::vector<int> fill(bin_start_.begin(), bin_start_.end() - 1);
  for (const Box& b : boxes) {
    bin_range(b, &j0, &j1, &i0, &i1);
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) entries_[size_t(fill[size_t(i) * bins_u_ + j]++)] = b.ref;
  }
}

bool ShadowCaster::cables_block(const Eigen::Vector3d& o, double u, double v) const {
  if (entries_.empty()) return false;
  const double fu = (u - u0_) * inv_bin_, fv = (v - v0_) * inv_bin_;
  if (!(fu >= 0 && fv >= 0 && fu < bins_u_ && fv < bins_v_)) return false;
  const size_t bin = size_t(int(fv)) * bins_u_ + size_t(int(fu));
  double t;
  for (int k = bin_start_[bin]; k < bin_start_[bin + 1]; ++k) {
    const SegmentRef& s = entries_[size_t(k)];
    const Cable& c = world_.cables[size_t(s.cable)];
    if (intersect_capsule(o, sun_, c.axis()[size_t(s.segment)], c.axis()[size_t(s.segment) + 1],
                          c.radius_m(), 1e3, &t))
      return true;
  }
  return false;
}

bool ShadowCaster::terrain_blocks(const Eigen::Vector3d& o) const {
  const Terrain::Grid& g = grid_;
  const Terrain& terrain = *world_.terrain;
  const double fx = (o.x() - g.x0_m) * inv_cell_, fy = (o.y() - g.y0_m) * inv_cell_;
  if (!sweep_ || !(o.z() >= terrain.min_height_m()) || !(fx >= 0) || !(fy >= 0) ||
      !(fx <= g.nx - 1) || !(fy <= g.ny - 1)) {
    double t;
    return terrain.intersect(o, sun_, 1e3, &t);
  }
  const int j = std::min(int(fx), g.nx - 2), i = std::min(int(fy), g.ny - 2);
  if (o.z() > sweep_->clear_at_cell(j, i)) return false;  // rising from above all it can meet
  return march_cells(o, j, i);
}

// The grid walk of Terrain::intersect at cell level, for a rising ray that
// starts in cell (j, i): it ends when the ray is above all that the sweep
// map says it can still pass over from the block it is in.
bool ShadowCaster::march_cells(const Eigen::Vector3d& origin, int j, int i) const {
  const Terrain::Grid& g = grid_;
  const double o[3] = {origin.x(), origin.y(), origin.z()}, d[3] = {sun_.x(), sun_.y(), sun_.z()};
  const double cell = g.cell_m, inv_cell = 1.0 / cell;
  const bool has_x = std::abs(d[0]) > 1e-15, has_y = std::abs(d[1]) > 1e-15;
  const int sj = d[0] > 0 ? 1 : -1, si = d[1] > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double tx = has_x ? (g.x0_m + (j + (d[0] > 0)) * cell - o[0]) / d[0] : kInf;
  double ty = has_y ? (g.y0_m + (i + (d[1] > 0)) * cell - o[1]) / d[1] : kInf;
  const double dtx = has_x ? cell / std::abs(d[0]) : kInf,
               dty = has_y ? cell / std::abs(d[1]) : kInf;
  // Beyond the terrain's top nothing is hit (Terrain::intersect's limit).
  const double t_top = std::min(1e3, (world_.terrain->max_height_m() - o[2]) / d[2]);
  double t = 0, hit;
  while (true) {
    const double te = std::min({tx, ty, t_top});
    if (te > t) {
      const float* r0 = g.h + size_t(i) * g.nx + j;
      if (patch_hit(r0, r0 + g.nx, g.x0_m + j * cell, g.y0_m + i * cell, inv_cell, o, d, t, te,
                    &hit))
        return true;
    }
    if (te >= t_top) return false;
    t = te;
    if (tx < ty) {
      j += sj;
      tx += dtx;
    } else {
      i += si;
      ty += dty;
    }
    if (unsigned(j) > unsigned(g.nx - 2) || unsigned(i) > unsigned(g.ny - 2)) return false;
    if (o[2] + d[2] * t > sweep_->clear_at_cell(j, i)) return false;
  }
}

bool ShadowCaster::in_shadow(const Eigen::Vector3d& o, HitKind self) const {
  const double u = o.dot(e1_), v = o.dot(e2_);
  if (cables_block(o, u, v)) return true;
  if (robot_casts_ && u >= robot_u_lo_ && u <= robot_u_hi_ && v >= robot_v_lo_ &&
      v <= robot_v_hi_) {
    double t;
    if (world_.robot.intersect(o, sun_, 1e3, &t, nullptr, nullptr)) return true;
  }
  return self != HitKind::kCable && world_.terrain && terrain_blocks(o);
}

}  // namespace nadir::sim
