// Terrain: the simulated test site as a height field with an albedo texture,
// generated from a description and a seed (thesis section 3.2: ditches, dirt
// mounds, cinder blocks, a wooden pallet; plus a slope).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace nadir::sim {

struct DitchSpec {  // a trough along a segment, cosine cross-section
  Eigen::Vector2d from_m{0, 0}, to_m{1, 0};
  double width_m = 0.4;
  double depth_m = 0.15;
};
struct MoundSpec {  // a smooth dirt bump
  Eigen::Vector2d center_m{0, 0};
  double radius_m = 0.4;
  double height_m = 0.15;
};
struct BlockSpec {  // a cinder block: a sharp box with a level top
  Eigen::Vector2d center_m{0, 0};
  Eigen::Vector3d size_m{0.39, 0.19, 0.20};  // length (along yaw), width, height
  double yaw_deg = 0;                        // bearing of the length axis
};
struct PalletSpec {  // a raised platform of deck boards with drop-off edges
  Eigen::Vector2d center_m{0, 0};
  Eigen::Vector2d size_m{1.2, 1.0};  // length (along yaw, = deck boards), width
  double height_m = 0.14;
  double yaw_deg = 0;
};
struct SlopeSpec {  // a planar ramp rising towards uphill_bearing_deg
  Eigen::Vector2d center_m{0, 0};
  Eigen::Vector2d size_m{1.5, 1.0};  // length (uphill), width
  double uphill_bearing_deg = 90;
  double angle_deg = 10;
};

struct TerrainSpec {
  Eigen::Vector2d size_m{6, 6};      // centred on the world origin
  double cell_m = 0.01;              // height-field spacing
  double texel_m = 0.003;            // albedo texture spacing
  double noise_amplitude_m = 0.008;  // gentle ground roughness (std dev)
  std::vector<DitchSpec> ditches;
  std::vector<MoundSpec> mounds;
  std::vector<BlockSpec> blocks;
  std::vector<PalletSpec> pallets;
  std::vector<SlopeSpec> slopes;
};

// Outside the grid the ground continues as the plane Z = 0 (the grid's noise
// fades out towards its border so the two meet).
class Terrain {
 public:
  Terrain() = default;
  static Terrain generate(const TerrainSpec& spec, std::uint32_t seed);

  // Bilinear height of the surface at a world point. (These three are
  // inline: the renderer calls them for every pixel.)
  double height_m(double x_m, double y_m) const;
  // Unit surface normal (world, pointing up) from central differences.
  Eigen::Vector3d normal(double x_m, double y_m) const;
  // Linear RGB albedo in [0, 1] at a world point.
  Eigen::Vector3f albedo(double x_m, double y_m) const;
  // normal() and albedo() of n points, as a renderer needs them per pixel:
  // the same values to rounding (one cell lookup shared by the normal's four
  // samples, reciprocals for divisions), in plain passes the compiler
  // vectorises (the normals' square roots and divisions dominate one by one).
  struct SurfaceBatch {
    std::vector<double> x_m, y_m;         // in: the points
    std::vector<double> nx, ny, nz;       // out: unit normals
    std::vector<Eigen::Vector3f> albedo;  // out
    std::vector<std::uint8_t> border;     // scratch
    void resize(size_t n);
  };
  void surfaces(SurfaceBatch& b) const;

  // First intersection of the ray origin + t * dir (t in (0, t_max]) with the
  // surface; exact for the bilinear patches. Returns false on a miss.
  bool intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_max,
                 double* t_hit) const;

  // Read-only view of the height samples and the coarse min/max mip, for
  // renderers that project the cells instead of marching rays.
  struct Grid {
    int nx = 0, ny = 0;         // height samples (nx - 1 by ny - 1 cells)
    double x0_m = 0, y0_m = 0;  // world position of sample (0, 0)
    double cell_m = 0;          // sample spacing
    const float* h = nullptr;   // ny * nx, row = y index; null: no grid
    int tile_cells = 0;         // cells per mip tile side
    int tiles_x = 0, tiles_y = 0;
    const float* tile_max = nullptr;  // per tile, over its samples
    const float* tile_min = nullptr;
  };
  Grid grid() const;
  static constexpr int kTile = 8;  // cells per coarse mip tile side

  double min_height_m() const { return min_h_; }
  double max_height_m() const { return max_h_; }
  const TerrainSpec& spec() const { return spec_; }

 private:
  friend struct TerrainBuilder;  // generate()'s phases (terrain_generate.cpp)
  Eigen::Vector3f albedo_beyond(double x_m, double y_m) const;   // outside the texture
  Eigen::Vector3f surface_albedo(double x_m, double y_m) const;  // albedo(), reciprocal
  bool intersect_grid(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t0, double t1,
                      double* t_hit) const;
  bool intersect_tile(int tj, int ti, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t0,
                      double t1, double* t_hit) const;

  TerrainSpec spec_;
  double inv_cell_ = 0, inv_texel_ = 0;  // 1 / cell_m, 1 / texel_m
  int nx_ = 0, ny_ = 0;                  // height samples
  double x0_ = 0, y0_ = 0;
  std::vector<float> h_;  // ny_ * nx_, row = y index
  // Per sample, interleaved: h(j + 1) - h(j - 1) and h(i + 1) - h(i - 1) in
  // metres (0 on the grid's edge). The normal's central differences at a
  // point are their bilinear blend, so surfaces() reads 8 values, not 12.
  std::vector<double> diff_m_;
  int tiles_x_ = 0, tiles_y_ = 0;  // coarse max/min mip for skipping
  std::vector<float> tile_max_, tile_min_;
  double min_h_ = 0, max_h_ = 0;
  cv::Mat albedo_;  // CV_8UC3 RGB, row = y index
  double tex_x0_ = 0, tex_y0_ = 0;
  std::uint32_t seed_ = 0;
};

inline double Terrain::height_m(double x_m, double y_m) const {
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

inline Eigen::Vector3d Terrain::normal(double x_m, double y_m) const {
  const double e = spec_.cell_m;
  double gx, gy;
  const double cell = spec_.cell_m;
  const double fxm = (x_m - e - x0_) / cell, fxp = (x_m + e - x0_) / cell;
  const double fym = (y_m - e - y0_) / cell, fyp = (y_m + e - y0_) / cell;
  if (!h_.empty() && fxm >= 0 && fym >= 0 && fxp <= nx_ - 1 && fyp <= ny_ - 1) {
    // All four samples inside: height_m's arithmetic without its checks.
    const double fx = (x_m - x0_) / cell, fy = (y_m - y0_) / cell;
    auto at = [&](double fxk, double fyk) {
      const int j = std::min(int(fxk), nx_ - 2), i = std::min(int(fyk), ny_ - 2);
      const double u = fxk - j, v = fyk - i;
      const float* r0 = &h_[size_t(i) * nx_ + j];
      const float* r1 = r0 + nx_;
      return (1 - v) * ((1 - u) * r0[0] + u * r0[1]) + v * ((1 - u) * r1[0] + u * r1[1]);
    };
    gx = (at(fxp, fy) - at(fxm, fy)) / (2 * e);
    gy = (at(fx, fyp) - at(fx, fym)) / (2 * e);
  } else {
    gx = (height_m(x_m + e, y_m) - height_m(x_m - e, y_m)) / (2 * e);
    gy = (height_m(x_m, y_m + e) - height_m(x_m, y_m - e)) / (2 * e);
  }
  return Eigen::Vector3d(-gx, -gy, 1).normalized();
}

inline Eigen::Vector3f Terrain::albedo(double x_m, double y_m) const {
  const double tx = spec_.texel_m;
  const double fx = (x_m - tex_x0_) / tx, fy = (y_m - tex_y0_) / tx;
  if (albedo_.data == nullptr || fx < 0 || fy < 0 || fx > albedo_.cols - 1 || fy > albedo_.rows - 1)
    return albedo_beyond(x_m, y_m);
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

inline Eigen::Vector3f Terrain::surface_albedo(double x_m, double y_m) const {
  const double tx = (x_m - tex_x0_) * inv_texel_, ty = (y_m - tex_y0_) * inv_texel_;
  if (albedo_.data == nullptr || !(tx >= 0) || !(ty >= 0) || !(tx < albedo_.cols - 2) ||
      !(ty < albedo_.rows - 2))
    return albedo(x_m, y_m);
  const int j = int(tx), i = int(ty);
  const float u = float(tx - j), v = float(ty - i);
  const cv::Vec3b* r0 = albedo_.ptr<cv::Vec3b>(i) + j;
  const cv::Vec3b* r1 = r0 + albedo_.cols;  // continuous: generate() creates it
  Eigen::Vector3f c;
  for (int k = 0; k < 3; ++k)
    c[k] =
        ((1 - v) * ((1 - u) * r0[0][k] + u * r0[1][k]) + v * ((1 - u) * r1[0][k] + u * r1[1][k])) *
        (1.0f / 255.0f);
  return c;
}

}  // namespace nadir::sim
