// Terrain generation from a description and a seed, phase by phase: the
// sample grid, the ground's roughness, landforms (slopes, mounds, ditches),
// rigid objects (pallets, blocks) with level tops, the coarse min/max mip, and
// the albedo texture. A feature only touches the samples and texels inside
// its bounding box; outside it its formula adds exactly nothing, so the
// result is that of evaluating every feature everywhere.
#include <algorithm>
#include <cmath>
#include <random>

#include "engine/sim/frames.h"
#include "engine/sim/noise.h"
#include "engine/sim/terrain.h"

namespace nadir::sim {
namespace {

constexpr int kTile = Terrain::kTile;  // cells per coarse mip tile side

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
  // Half extents of the axis-aligned box around a length x width rectangle.
  Eigen::Vector2d half_box(double length, double width) const {
    return 0.5 * length * along.cwiseAbs() + 0.5 * width * across.cwiseAbs();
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

// Sample indices [i0, i1] x [j0, j1] of a lattice (origin x0, y0, spacing
// step, nx by ny) covering a world box, with a sample of slack for rounding.
struct IndexBox {
  int i0 = 0, i1 = -1, j0 = 0, j1 = -1;
};
IndexBox lattice_box(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double x0, double y0,
                     double step, int nx, int ny) {
  auto first = [&](double v, double v0) {
    return int(std::clamp(std::floor((v - v0) / step) - 1, -1.0, 1e9));
  };
  auto last = [&](double v, double v0, int n) {
    return int(std::clamp(std::ceil((v - v0) / step) + 1, -1.0, double(n - 1)));
  };
  IndexBox b;
  b.j0 = std::max(0, first(lo.x(), x0));
  b.j1 = last(hi.x(), x0, nx);
  b.i0 = std::max(0, first(lo.y(), y0));
  b.i1 = last(hi.y(), y0, ny);
  return b;
}

}  // namespace

// Each phase of Terrain::generate (a friend of Terrain).
struct TerrainBuilder {
  Terrain& t;
  const TerrainSpec& spec;
  std::mt19937& rng;

  Eigen::Vector2d pos(int i, int j) const {
    return Eigen::Vector2d(t.x0_ + j * spec.cell_m, t.y0_ + i * spec.cell_m);
  }
  IndexBox samples(const Eigen::Vector2d& center, const Eigen::Vector2d& half) const {
    return lattice_box(center - half, center + half, t.x0_, t.y0_, spec.cell_m, t.nx_, t.ny_);
  }
  // f(position, height) over the samples of a box.
  template <typename F>
  void for_each(const IndexBox& b, F&& f) {
    for (int i = b.i0; i <= b.i1; ++i)
      for (int j = b.j0; j <= b.j1; ++j) f(pos(i, j), t.h_[size_t(i) * t.nx_ + j]);
  }

  void layout() {
    const double cell = spec.cell_m;
    t.nx_ = int(std::lround(spec.size_m.x() / cell)) + 1;
    t.ny_ = int(std::lround(spec.size_m.y() / cell)) + 1;
    t.x0_ = -0.5 * (t.nx_ - 1) * cell;
    t.y0_ = -0.5 * (t.ny_ - 1) * cell;
  }

  // Gentle multi-scale roughness, normalised to the requested std dev and
  // faded out near the border to meet the Z = 0 plane outside.
  void roughness() {
    const double cell = spec.cell_m;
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
  }

  void landforms() {
    for (const SlopeSpec& s : spec.slopes) {
      const double rise = std::tan(s.angle_deg * M_PI / 180.0);
      const RectFrame frame(s.center_m, s.uphill_bearing_deg);
      for_each(samples(s.center_m, frame.half_box(s.size_m.x(), s.size_m.y())),
               [&](const Eigen::Vector2d& p, float& h) {
                 const Eigen::Vector2d l = frame.local(p);
                 if (std::abs(l.x()) <= 0.5 * s.size_m.x() && std::abs(l.y()) <= 0.5 * s.size_m.y())
                   h += float(rise * (l.x() + 0.5 * s.size_m.x()));
               });
    }
    // Adding a mound's zero far from it still turns -0 into +0 (the fade
    // leaves signed zeros at the border): do that once for every sample.
    if (!spec.mounds.empty())
      for (float& h : t.h_) h += 0.0f;
    for (const MoundSpec& m : spec.mounds) {
      for_each(samples(m.center_m, Eigen::Vector2d::Constant(m.radius_m)),
               [&](const Eigen::Vector2d& p, float& h) {
                 h += float(m.height_m * cosine_bump((p - m.center_m).norm(), m.radius_m));
               });
    }
    for (const DitchSpec& d : spec.ditches) {
      const Eigen::Vector2d lo = d.from_m.cwiseMin(d.to_m).array() - 0.5 * d.width_m;
      const Eigen::Vector2d hi = d.from_m.cwiseMax(d.to_m).array() + 0.5 * d.width_m;
      for_each(lattice_box(lo, hi, t.x0_, t.y0_, spec.cell_m, t.nx_, t.ny_),
               [&](const Eigen::Vector2d& p, float& h) {
                 h -= float(d.depth_m *
                            cosine_bump(segment_distance(p, d.from_m, d.to_m), 0.5 * d.width_m));
               });
    }
  }

  // Rigid objects keep a level top: their height over the ground under their
  // centre (so a block on a mound stands on it, not sunk into it).
  void rigid_objects() {
    auto place_box = [&](const Eigen::Vector2d& c, double length, double width, double height,
                         double yaw_deg) {
      const float top = float(t.height_m(c.x(), c.y()) + height);
      const RectFrame frame(c, yaw_deg);
      for_each(samples(c, frame.half_box(length, width)), [&](const Eigen::Vector2d& p, float& h) {
        const Eigen::Vector2d l = frame.local(p);
        if (std::abs(l.x()) <= 0.5 * length && std::abs(l.y()) <= 0.5 * width) h = std::max(h, top);
      });
    };
    for (const PalletSpec& p : spec.pallets)
      place_box(p.center_m, p.size_m.x(), p.size_m.y(), p.height_m, p.yaw_deg);
    for (const BlockSpec& b : spec.blocks)
      place_box(b.center_m, b.size_m.x(), b.size_m.y(), b.size_m.z(), b.yaw_deg);
  }

  void mip() {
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
  }

  // The central differences of every inner sample (see Terrain::diff_m_).
  void differences() {
    t.diff_m_.assign(2 * size_t(t.nx_) * t.ny_, 0.0);
    for (int i = 1; i + 1 < t.ny_; ++i)
      for (int j = 1; j + 1 < t.nx_; ++j) {
        const float* h = &t.h_[size_t(i) * t.nx_ + j];
        double* d = &t.diff_m_[2 * (size_t(i) * t.nx_ + j)];
        d[0] = double(h[1]) - double(h[-1]);
        d[1] = double(h[t.nx_]) - double(h[-t.nx_]);
      }
  }

  void texture(std::uint32_t seed);
};

// Albedo: soil at several scales (stereo needs texture everywhere), darker
// damp ditches, drier mounds, patches of dry grass, wooden deck boards with
// grain and gaps, grey speckled cinder blocks with their two cavities. Row by
// row: the soil of the whole row, then each feature over its columns.
void TerrainBuilder::texture(std::uint32_t seed) {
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
  auto texels = [&](const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
    return lattice_box(lo, hi, t.tex_x0_, t.tex_y0_, tx, tw, th);
  };
  auto around = [&](const Eigen::Vector2d& c, const Eigen::Vector2d& half) {
    return texels(c - half, c + half);
  };
  std::vector<IndexBox> ditch_box, mound_box, pallet_box, block_box;
  std::vector<RectFrame> pallet_frames, block_frames;
  for (const DitchSpec& d : spec.ditches)
    ditch_box.push_back(texels(d.from_m.cwiseMin(d.to_m).array() - 0.5 * d.width_m,
                               d.from_m.cwiseMax(d.to_m).array() + 0.5 * d.width_m));
  for (const MoundSpec& m : spec.mounds)
    mound_box.push_back(around(m.center_m, Eigen::Vector2d::Constant(m.radius_m)));
  for (const PalletSpec& pa : spec.pallets) {
    pallet_frames.emplace_back(pa.center_m, pa.yaw_deg);
    pallet_box.push_back(
        around(pa.center_m, pallet_frames.back().half_box(pa.size_m.x(), pa.size_m.y())));
  }
  for (const BlockSpec& b : spec.blocks) {
    block_frames.emplace_back(b.center_m, b.yaw_deg);
    block_box.push_back(
        around(b.center_m, block_frames.back().half_box(b.size_m.x(), b.size_m.y())));
  }
  // Feature k's columns in row i, or none.
  auto columns = [](const IndexBox& b, int i, int* j0, int* j1) {
    *j0 = b.j0;
    *j1 = b.i0 <= i && i <= b.i1 ? b.j1 : b.j0 - 1;
  };
  std::vector<Eigen::Vector3f> row_c(static_cast<size_t>(tw));
  t.albedo_.create(th, tw, CV_8UC3);
  int j0, j1;
  for (int i = 0; i < th; ++i) {
    const double y = t.tex_y0_ + i * tx;
    for (int j = 0; j < tw; ++j) {
      const float n = soil.at<float>(i, j);
      Eigen::Vector3f c(0.46f, 0.36f, 0.26f);
      c *= 1.0f + 0.45f * n;
      const float g = std::clamp((grass.at<float>(i, j) - 0.35f) * 3.0f, 0.0f, 0.8f);
      row_c[size_t(j)] = (1 - g) * c + g * Eigen::Vector3f(0.40f, 0.42f, 0.22f) * (1.0f + 0.5f * n);
    }
    for (size_t k = 0; k < spec.ditches.size(); ++k) {
      const DitchSpec& d = spec.ditches[k];
      columns(ditch_box[k], i, &j0, &j1);
      for (int j = j0; j <= j1; ++j) {
        const Eigen::Vector2d p(t.tex_x0_ + j * tx, y);
        const double b = cosine_bump(segment_distance(p, d.from_m, d.to_m), 0.5 * d.width_m);
        row_c[size_t(j)] *= float(1.0 - 0.35 * b);
      }
    }
    for (size_t k = 0; k < spec.mounds.size(); ++k) {
      const MoundSpec& m = spec.mounds[k];
      columns(mound_box[k], i, &j0, &j1);
      for (int j = j0; j <= j1; ++j) {
        const Eigen::Vector2d p(t.tex_x0_ + j * tx, y);
        const double b = cosine_bump((p - m.center_m).norm(), m.radius_m);
        Eigen::Vector3f& c = row_c[size_t(j)];
        c = c * float(1.0 + 0.25 * b) + Eigen::Vector3f(0.04f, 0.0f, -0.02f) * float(b);
      }
    }
    for (size_t k = 0; k < spec.pallets.size(); ++k) {
      const PalletSpec& pa = spec.pallets[k];
      columns(pallet_box[k], i, &j0, &j1);
      for (int j = j0; j <= j1; ++j) {
        const Eigen::Vector2d p(t.tex_x0_ + j * tx, y);
        const Eigen::Vector2d l = pallet_frames[k].local(p);
        if (std::abs(l.x()) > 0.5 * pa.size_m.x() || std::abs(l.y()) > 0.5 * pa.size_m.y())
          continue;
        const float n = soil.at<float>(i, j);
        const double pitch = 0.125, board = 0.10;  // deck boards along the length axis
        const double w = l.y() + 0.5 * pa.size_m.y();
        const int index = int(std::floor(w / pitch));
        Eigen::Vector3f& c = row_c[size_t(j)];
        if (w - index * pitch > board) {
          c = Eigen::Vector3f(0.10f, 0.08f, 0.06f) * (1.0f + 0.3f * n);
        } else {
          const float tint = 0.85f + 0.3f * hash_unit(std::uint32_t(index), seed, 7u);
          const float rings = float(std::sin(2 * M_PI * (w / 0.007) + 6.0 * grain.at<float>(i, j)));
          c = Eigen::Vector3f(0.74f, 0.60f, 0.42f) * tint * (1.0f + 0.12f * rings + 0.2f * n);
        }
      }
    }
    for (size_t k = 0; k < spec.blocks.size(); ++k) {
      const BlockSpec& b = spec.blocks[k];
      columns(block_box[k], i, &j0, &j1);
      for (int j = j0; j <= j1; ++j) {
        const Eigen::Vector2d p(t.tex_x0_ + j * tx, y);
        const Eigen::Vector2d l = block_frames[k].local(p);
        const double hl = 0.5 * b.size_m.x(), hw = 0.5 * b.size_m.y();
        if (std::abs(l.x()) > hl || std::abs(l.y()) > hw) continue;
        const float n = soil.at<float>(i, j);
        const double wall = 0.03;
        const bool cavity = std::abs(l.y()) < hw - wall && std::abs(l.x()) < hl - wall &&
                            std::abs(l.x()) > 0.5 * wall;
        const float speck = hash_unit(std::uint32_t(i), std::uint32_t(j), seed ^ 0xB10Cu);
        row_c[size_t(j)] =
            cavity ? Eigen::Vector3f(0.12f, 0.12f, 0.12f) * (1.0f + 0.4f * n)
                   : Eigen::Vector3f(0.58f, 0.58f, 0.56f) * (0.8f + 0.4f * speck + 0.15f * n);
      }
    }
    cv::Vec3b* row = t.albedo_.ptr<cv::Vec3b>(i);
    for (int j = 0; j < tw; ++j)
      for (int k = 0; k < 3; ++k)
        row[j][k] = cv::saturate_cast<uchar>(255.0f * row_c[size_t(j)][k]);
  }
}

Terrain Terrain::generate(const TerrainSpec& spec, std::uint32_t seed) {
  Terrain t;
  t.spec_ = spec;
  t.inv_cell_ = 1.0 / spec.cell_m;
  t.inv_texel_ = 1.0 / spec.texel_m;
  t.seed_ = seed;
  std::mt19937 rng(seed * 2654435761u + 17u);
  TerrainBuilder b{t, spec, rng};
  b.layout();
  b.roughness();
  b.landforms();
  b.rigid_objects();
  b.mip();
  b.differences();
  b.texture(seed);
  return t;
}

}  // namespace nadir::sim
