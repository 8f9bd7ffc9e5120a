// Terrain generation (height field + albedo) and exact ray intersection with
// the bilinear height field, using a coarse min/max mip to skip empty space.
#include "engine/sim/terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "engine/sim/frames.h"
#include "engine/sim/noise.h"

namespace nadir::sim {
namespace {

constexpr int kTile = 8;  // cells per coarse tile side
constexpr double kInf = std::numeric_limits<double>::infinity();

// A rectangle whose length axis points at bearing yaw_deg; local() gives a
// point's coordinates (along length, along width) relative to its centre.
struct RectFrame {
  RectFrame(const Eigen::Vector2d& center, double yaw_deg) : c(center) {
    const Eigen::Vector3d a = bearing_direction(yaw_deg);
    along = Eigen::Vector2d(a.x(), a.y());
    across = Eigen::Vector2d(a.y(), -a.x());
  }
  Eigen::Vector2d local(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - c;
    return Eigen::Vector2d(d.dot(along), d.dot(across));
  }
  Eigen::Vector2d c, along, across;
};

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double cosine_bump(double d, double half_width) {
  return d >= half_width ? 0.0 : 0.5 * (1.0 + std::cos(M_PI * d / half_width));
}

// Visits the cells of a uniform grid crossed by the 2-D projection of a ray,
// in order, over t in [t0, t1]. visit(j, i, ta, tb) returns true to stop.
template <typename Visit>
bool walk_grid(double ox, double oy, double dx, double dy, double t0, double t1, double gx0,
               double gy0, double size, int ncols, int nrows, Visit&& visit) {
  if (t1 <= t0 || ncols <= 0 || nrows <= 0) return false;
  const double tm = t0 + 1e-9 * std::max(1.0, t1 - t0);
  int j = std::clamp(int(std::floor((ox + dx * tm - gx0) / size)), 0, ncols - 1);
  int i = std::clamp(int(std::floor((oy + dy * tm - gy0) / size)), 0, nrows - 1);
  const int sj = dx > 0 ? 1 : -1, si = dy > 0 ? 1 : -1;
  double tx = std::abs(dx) > 1e-15 ? (gx0 + (j + (dx > 0)) * size - ox) / dx : kInf;
  double ty = std::abs(dy) > 1e-15 ? (gy0 + (i + (dy > 0)) * size - oy) / dy : kInf;
  const double dtx = std::abs(dx) > 1e-15 ? size / std::abs(dx) : kInf;
  const double dty = std::abs(dy) > 1e-15 ? size / std::abs(dy) : kInf;
  double t = t0;
  while (true) {
    const double te = std::min({tx, ty, t1});
    if (te > t && visit(j, i, t, te)) return true;
    if (te >= t1) return false;
    t = te;
    if (tx < ty) {
      j += sj;
      tx += dtx;
    } else {
      i += si;
      ty += dty;
    }
    if (j < 0 || j >= ncols || i < 0 || i >= nrows) return false;
  }
}

// Smallest root of c2 s^2 + c1 s + c0 in [0, s_max].
bool first_root(double c2, double c1, double c0, double s_max, double* s) {
  if (c0 >= 0) {  // already at or below the surface
    *s = 0;
    return true;
  }
  double r[2];
  int n = 0;
  if (std::abs(c2) < 1e-12) {
    if (std::abs(c1) < 1e-15) return false;
    r[n++] = -c0 / c1;
  } else {
    const double disc = c1 * c1 - 4 * c2 * c0;
    if (disc < 0) return false;
    const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
    r[n++] = q / c2;
    if (q != 0) r[n++] = c0 / q;
  }
  double best = kInf;
  for (int k = 0; k < n; ++k)
    if (r[k] >= 0 && r[k] <= s_max) best = std::min(best, r[k]);
  if (best == kInf) return false;
  *s = best;
  return true;
}

}  // namespace

Terrain Terrain::generate(const TerrainSpec& spec, std::uint32_t seed) {
  Terrain t;
  t.spec_ = spec;
  t.seed_ = seed;
  const double cell = spec.cell_m;
  t.nx_ = int(std::lround(spec.size_m.x() / cell)) + 1;
  t.ny_ = int(std::lround(spec.size_m.y() / cell)) + 1;
  t.x0_ = -0.5 * (t.nx_ - 1) * cell;
  t.y0_ = -0.5 * (t.ny_ - 1) * cell;
  std::mt19937 rng(seed * 2654435761u + 17u);

  // Gentle multi-scale roughness, normalised to the requested std dev and
  // faded out near the border to meet the Z = 0 plane outside.
  cv::Mat noise = cv::Mat::zeros(t.ny_, t.nx_, CV_32F);
  const double octaves_m[] = {1.5, 0.5, 0.15, 0.05};
  const double weights[] = {1.0, 0.5, 0.25, 0.12};
  for (int k = 0; k < 4; ++k)
    noise += weights[k] * smooth_noise_field(t.ny_, t.nx_, octaves_m[k] / cell, rng);
  cv::Scalar mean, stddev;
  cv::meanStdDev(noise, mean, stddev);
  const double scale = stddev[0] > 0 ? spec.noise_amplitude_m / stddev[0] : 0.0;
  t.h_.assign(size_t(t.nx_) * t.ny_, 0.0f);
  const double fade_m = 0.3;
  for (int i = 0; i < t.ny_; ++i) {
    for (int j = 0; j < t.nx_; ++j) {
      const double edge = std::min({j, i, t.nx_ - 1 - j, t.ny_ - 1 - i}) * cell;
      const double w = std::clamp(edge / fade_m, 0.0, 1.0);
      t.h_[size_t(i) * t.nx_ + j] =
          float((noise.at<float>(i, j) - mean[0]) * scale * w * w * (3 - 2 * w));
    }
  }
  auto pos = [&](int i, int j) { return Eigen::Vector2d(t.x0_ + j * cell, t.y0_ + i * cell); };
  auto for_each = [&](auto&& f) {
    for (int i = 0; i < t.ny_; ++i)
      for (int j = 0; j < t.nx_; ++j) f(pos(i, j), t.h_[size_t(i) * t.nx_ + j]);
  };
  for (const SlopeSpec& s : spec.slopes) {
    const double rise = std::tan(s.angle_deg * M_PI / 180.0);
    const RectFrame frame(s.center_m, s.uphill_bearing_deg);
    for_each([&](const Eigen::Vector2d& p, float& h) {
      const Eigen::Vector2d l = frame.local(p);
      if (std::abs(l.x()) <= 0.5 * s.size_m.x() && std::abs(l.y()) <= 0.5 * s.size_m.y())
        h += float(rise * (l.x() + 0.5 * s.size_m.x()));
    });
  }
  for (const MoundSpec& m : spec.mounds) {
    for_each([&](const Eigen::Vector2d& p, float& h) {
      h += float(m.height_m * cosine_bump((p - m.center_m).norm(), m.radius_m));
    });
  }
  for (const DitchSpec& d : spec.ditches) {
    for_each([&](const Eigen::Vector2d& p, float& h) {
      h -= float(d.depth_m * cosine_bump(segment_distance(p, d.from_m, d.to_m), 0.5 * d.width_m));
    });
  }
  // Rigid objects keep a level top: their height over the ground under their
  // centre (so a block on a mound stands on it, not sunk into it).
  auto place_box = [&](const Eigen::Vector2d& c, double length, double width, double height,
                       double yaw_deg) {
    const float top = float(t.height_m(c.x(), c.y()) + height);
    const RectFrame frame(c, yaw_deg);
    for_each([&](const Eigen::Vector2d& p, float& h) {
      const Eigen::Vector2d l = frame.local(p);
      if (std::abs(l.x()) <= 0.5 * length && std::abs(l.y()) <= 0.5 * width) h = std::max(h, top);
    });
  };
  for (const PalletSpec& p : spec.pallets)
    place_box(p.center_m, p.size_m.x(), p.size_m.y(), p.height_m, p.yaw_deg);
  for (const BlockSpec& b : spec.blocks)
    place_box(b.center_m, b.size_m.x(), b.size_m.y(), b.size_m.z(), b.yaw_deg);

  // Coarse mip.
  const int ncx = t.nx_ - 1, ncy = t.ny_ - 1;
  t.tiles_x_ = (ncx + kTile - 1) / kTile;
  t.tiles_y_ = (ncy + kTile - 1) / kTile;
  t.tile_max_.assign(size_t(t.tiles_x_) * t.tiles_y_, -1e9f);
  t.tile_min_.assign(size_t(t.tiles_x_) * t.tiles_y_, 1e9f);
  for (int ti = 0; ti < t.tiles_y_; ++ti)
    for (int tj = 0; tj < t.tiles_x_; ++tj) {
      float mx = -1e9f, mn = 1e9f;
      for (int i = ti * kTile; i <= std::min((ti + 1) * kTile, t.ny_ - 1); ++i)
        for (int j = tj * kTile; j <= std::min((tj + 1) * kTile, t.nx_ - 1); ++j) {
          mx = std::max(mx, t.h_[size_t(i) * t.nx_ + j]);
          mn = std::min(mn, t.h_[size_t(i) * t.nx_ + j]);
        }
      t.tile_max_[size_t(ti) * t.tiles_x_ + tj] = mx;
      t.tile_min_[size_t(ti) * t.tiles_x_ + tj] = mn;
    }
  const auto [mn, mx] = std::minmax_element(t.h_.begin(), t.h_.end());
  t.min_h_ = std::min(0.0, double(*mn));  // the plane outside is at 0
  t.max_h_ = std::max(0.0, double(*mx));

  // Albedo: soil at several scales (stereo needs texture everywhere), darker
  // damp ditches, drier mounds, patches of dry grass, wooden deck boards with
  // grain and gaps, grey speckled cinder blocks with their two cavities.
  const double tx = spec.texel_m;
  const int tw = int(std::lround(spec.size_m.x() / tx)) + 1;
  const int th = int(std::lround(spec.size_m.y() / tx)) + 1;
  t.tex_x0_ = -0.5 * (tw - 1) * tx;
  t.tex_y0_ = -0.5 * (th - 1) * tx;
  cv::Mat soil = cv::Mat::zeros(th, tw, CV_32F);
  const double tex_octaves_m[] = {0.4, 0.12, 0.04, 0.012, 0.003};
  const double tex_weights[] = {0.35, 0.3, 0.35, 0.4, 0.3};
  for (int k = 0; k < 5; ++k)
    soil += tex_weights[k] * smooth_noise_field(th, tw, tex_octaves_m[k] / tx, rng);
  const cv::Mat grass = smooth_noise_field(th, tw, 0.25 / tx, rng);
  const cv::Mat grain = smooth_noise_field(th, tw, 0.02 / tx, rng);
  std::vector<RectFrame> pallet_frames, block_frames;
  for (const PalletSpec& pa : spec.pallets) pallet_frames.emplace_back(pa.center_m, pa.yaw_deg);
  for (const BlockSpec& b : spec.blocks) block_frames.emplace_back(b.center_m, b.yaw_deg);
  t.albedo_.create(th, tw, CV_8UC3);
  for (int i = 0; i < th; ++i) {
    cv::Vec3b* row = t.albedo_.ptr<cv::Vec3b>(i);
    for (int j = 0; j < tw; ++j) {
      const Eigen::Vector2d p(t.tex_x0_ + j * tx, t.tex_y0_ + i * tx);
      const float n = soil.at<float>(i, j);
      Eigen::Vector3f c(0.46f, 0.36f, 0.26f);
      c *= 1.0f + 0.45f * n;
      const float g = std::clamp((grass.at<float>(i, j) - 0.35f) * 3.0f, 0.0f, 0.8f);
      c = (1 - g) * c + g * Eigen::Vector3f(0.40f, 0.42f, 0.22f) * (1.0f + 0.5f * n);
      for (const DitchSpec& d : spec.ditches) {
        const double b = cosine_bump(segment_distance(p, d.from_m, d.to_m), 0.5 * d.width_m);
        c *= float(1.0 - 0.35 * b);
      }
      for (const MoundSpec& m : spec.mounds) {
        const double b = cosine_bump((p - m.center_m).norm(), m.radius_m);
        c = c * float(1.0 + 0.25 * b) + Eigen::Vector3f(0.04f, 0.0f, -0.02f) * float(b);
      }
      for (size_t k = 0; k < spec.pallets.size(); ++k) {
        const PalletSpec& pa = spec.pallets[k];
        const Eigen::Vector2d l = pallet_frames[k].local(p);
        if (std::abs(l.x()) > 0.5 * pa.size_m.x() || std::abs(l.y()) > 0.5 * pa.size_m.y())
          continue;
        const double pitch = 0.125, board = 0.10;  // deck boards along the length axis
        const double w = l.y() + 0.5 * pa.size_m.y();
        const int index = int(std::floor(w / pitch));
        if (w - index * pitch > board) {
          c = Eigen::Vector3f(0.10f, 0.08f, 0.06f) * (1.0f + 0.3f * n);
        } else {
          const float tint = 0.85f + 0.3f * hash_unit(std::uint32_t(index), seed, 7u);
          const float rings = float(std::sin(2 * M_PI * (w / 0.007) + 6.0 * grain.at<float>(i, j)));
          c = Eigen::Vector3f(0.74f, 0.60f, 0.42f) * tint * (1.0f + 0.12f * rings + 0.2f * n);
        }
      }
      for (size_t k = 0; k < spec.blocks.size(); ++k) {
        const BlockSpec& b = spec.blocks[k];
        const Eigen::Vector2d l = block_frames[k].local(p);
        const double hl = 0.5 * b.size_m.x(), hw = 0.5 * b.size_m.y();
        if (std::abs(l.x()) > hl || std::abs(l.y()) > hw) continue;
        const double wall = 0.03;
        const bool cavity = std::abs(l.y()) < hw - wall && std::abs(l.x()) < hl - wall &&
                            std::abs(l.x()) > 0.5 * wall;
        const float speck = hash_unit(std::uint32_t(i), std::uint32_t(j), seed ^ 0xB10Cu);
        c = cavity ? Eigen::Vector3f(0.12f, 0.12f, 0.12f) * (1.0f + 0.4f * n)
                   : Eigen::Vector3f(0.58f, 0.58f, 0.56f) * (0.8f + 0.4f * speck + 0.15f * n);
      }
      for (int k = 0; k < 3; ++k) row[j][k] = cv::saturate_cast<uchar>(255.0f * c[k]);
    }
  }
  return t;
}

double Terrain::height_m(double x_m, double y_m) const {
  if (h_.empty()) return 0;
  const double cell = spec_.cell_m;
  const double fx = (x_m - x0_) / cell, fy = (y_m - y0_) / cell;
  if (fx < 0 || fy < 0 || fx > nx_ - 1 || fy > ny_ - 1) return 0;
  const int j = std::min(int(fx), nx_ - 2), i = std::min(int(fy), ny_ - 2);
  const double u = fx - j, v = fy - i;
  const float* r0 = &h_[size_t(i) * nx_ + j];
  const float* r1 = r0 + nx_;
  return (1 - v) * ((1 - u) * r0[0] + u * r0[1]) + v * ((1 - u) * r1[0] + u * r1[1]);
}

Eigen::Vector3d Terrain::normal(double x_m, double y_m) const {
  const double e = spec_.cell_m;
  const double gx = (height_m(x_m + e, y_m) - height_m(x_m - e, y_m)) / (2 * e);
  const double gy = (height_m(x_m, y_m + e) - height_m(x_m, y_m - e)) / (2 * e);
  return Eigen::Vector3d(-gx, -gy, 1).normalized();
}

Eigen::Vector3f Terrain::albedo(double x_m, double y_m) const {
  const double tx = spec_.texel_m;
  const double fx = (x_m - tex_x0_) / tx, fy = (y_m - tex_y0_) / tx;
  if (albedo_.empty() || fx < 0 || fy < 0 || fx > albedo_.cols - 1 || fy > albedo_.rows - 1) {
    // Beyond the site: plain soil from hashed noise at a few scales.
    const float n = 0.5f * value_noise(x_m / 0.15, y_m / 0.15, seed_) +
                    0.3f * value_noise(x_m / 0.03, y_m / 0.03, seed_ + 1) +
                    0.3f * value_noise(x_m / 0.008, y_m / 0.008, seed_ + 2);
    return Eigen::Vector3f(0.46f, 0.36f, 0.26f) * (1.0f + 0.45f * n);
  }
  const int j = std::min(int(fx), albedo_.cols - 2), i = std::min(int(fy), albedo_.rows - 2);
  const float u = float(fx - j), v = float(fy - i);
  const cv::Vec3b* r0 = albedo_.ptr<cv::Vec3b>(i) + j;
  const cv::Vec3b* r1 = albedo_.ptr<cv::Vec3b>(i + 1) + j;
  Eigen::Vector3f c;
  for (int k = 0; k < 3; ++k)
    c[k] =
        ((1 - v) * ((1 - u) * r0[0][k] + u * r0[1][k]) + v * ((1 - u) * r1[0][k] + u * r1[1][k])) *
        (1.0f / 255.0f);
  return c;
}

bool Terrain::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max,
                        double* t_hit) const {
  // The part of the ray inside the height range [min_h, max_h].
  double ta = 0, tb = t_max;
  if (d.z() < 0) {
    if (o.z() > max_h_) ta = (max_h_ - o.z()) / d.z();
    tb = std::min(tb, (min_h_ - o.z()) / d.z());
  } else if (o.z() > max_h_) {
    return false;
  } else if (d.z() > 0) {
    tb = std::min(tb, (max_h_ - o.z()) / d.z());
  }
  if (ta > tb) return false;
  double best = kInf;
  // The plane Z = 0 beyond the grid.
  if (d.z() < 0 && o.z() > 0) {
    const double tp = -o.z() / d.z();
    const double px = o.x() + tp * d.x(), py = o.y() + tp * d.y();
    const bool outside = h_.empty() || px < x0_ || py < y0_ ||
                         px > x0_ + (nx_ - 1) * spec_.cell_m || py > y0_ + (ny_ - 1) * spec_.cell_m;
    if (outside && tp > 0 && tp <= t_max) best = tp;
  }
  if (!h_.empty()) {
    // Clip to the grid's XY box.
    double g0 = ta, g1 = tb;
    const double lo[2] = {x0_, y0_};
    const double hi[2] = {x0_ + (nx_ - 1) * spec_.cell_m, y0_ + (ny_ - 1) * spec_.cell_m};
    for (int k = 0; k < 2 && g0 <= g1; ++k) {
      if (std::abs(d[k]) < 1e-15) {
        if (o[k] < lo[k] || o[k] > hi[k]) g1 = -1;
      } else {
        double t0 = (lo[k] - o[k]) / d[k], t1 = (hi[k] - o[k]) / d[k];
        if (t0 > t1) std::swap(t0, t1);
        g0 = std::max(g0, t0);
        g1 = std::min(g1, t1);
      }
    }
    double tg;
    if (g0 <= g1 && g0 < best && intersect_grid(o, d, g0, std::min(g1, best), &tg))
      best = std::min(best, tg);
  }
  if (best == kInf) return false;
  *t_hit = best;
  return true;
}

bool Terrain::intersect_grid(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t0,
                             double t1, double* t_hit) const {
  const double tile_m = kTile * spec_.cell_m;
  return walk_grid(o.x(), o.y(), d.x(), d.y(), t0, t1, x0_, y0_, tile_m, tiles_x_, tiles_y_,
                   [&](int tj, int ti, double ta, double tb) {
                     const double zmin = std::min(o.z() + d.z() * ta, o.z() + d.z() * tb);
                     if (zmin > tile_max_[size_t(ti) * tiles_x_ + tj]) return false;
                     return intersect_tile(tj, ti, o, d, ta, tb, t_hit);
                   });
}

bool Terrain::intersect_tile(int tj, int ti, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                             double t0, double t1, double* t_hit) const {
  const double cell = spec_.cell_m;
  const int j0 = tj * kTile, i0 = ti * kTile;
  const int ncols = std::min(kTile, nx_ - 1 - j0), nrows = std::min(kTile, ny_ - 1 - i0);
  return walk_grid(o.x(), o.y(), d.x(), d.y(), t0, t1, x0_ + j0 * cell, y0_ + i0 * cell, cell,
                   ncols, nrows, [&](int lj, int li, double ta, double tb) {
                     const int j = j0 + lj, i = i0 + li;
                     const float* r0 = &h_[size_t(i) * nx_ + j];
                     const float* r1 = r0 + nx_;
                     const double za = o.z() + d.z() * ta, zb = o.z() + d.z() * tb;
                     if (std::min(za, zb) > std::max({r0[0], r0[1], r1[0], r1[1]})) return false;
                     const double A = r0[0], B = r0[1] - r0[0], C = r1[0] - r0[0],
                                  D = r0[0] - r0[1] - r1[0] + r1[1];
                     const double u0 = (o.x() + d.x() * ta - (x0_ + j * cell)) / cell;
                     const double v0 = (o.y() + d.y() * ta - (y0_ + i * cell)) / cell;
                     const double du = d.x() / cell, dv = d.y() / cell;
                     const double c2 = D * du * dv;
                     const double c1 = B * du + C * dv + D * (u0 * dv + v0 * du) - d.z();
                     const double c0 = A + B * u0 + C * v0 + D * u0 * v0 - za;
                     double s;
                     if (!first_root(c2, c1, c0, tb - ta, &s)) return false;
                     *t_hit = ta + s;
                     return true;
                   });
}

}  // namespace nadir::sim
