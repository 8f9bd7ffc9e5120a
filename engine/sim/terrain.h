// Terrain: the simulated test site as a height field with an albedo texture,
// generated from a description and a seed (thesis section 3.2: ditches, dirt
// mounds, cinder blocks, a wooden pallet; plus a slope).
#pragma once

#include <Eigen/Core>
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

  // Bilinear height of the surface at a world point.
  double height_m(double x_m, double y_m) const;
  // Unit surface normal (world, pointing up) from central differences.
  Eigen::Vector3d normal(double x_m, double y_m) const;
  // Linear RGB albedo in [0, 1] at a world point.
  Eigen::Vector3f albedo(double x_m, double y_m) const;

  // First intersection of the ray origin + t * dir (t in (0, t_max]) with the
  // surface; exact for the bilinear patches. Returns false on a miss.
  bool intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_max,
                 double* t_hit) const;

  double min_height_m() const { return min_h_; }
  double max_height_m() const { return max_h_; }
  const TerrainSpec& spec() const { return spec_; }

 private:
  bool intersect_grid(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t0, double t1,
                      double* t_hit) const;
  bool intersect_tile(int tj, int ti, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t0,
                      double t1, double* t_hit) const;

  TerrainSpec spec_;
  int nx_ = 0, ny_ = 0;  // height samples
  double x0_ = 0, y0_ = 0;
  std::vector<float> h_;           // ny_ * nx_, row = y index
  int tiles_x_ = 0, tiles_y_ = 0;  // coarse max/min mip for skipping
  std::vector<float> tile_max_, tile_min_;
  double min_h_ = 0, max_h_ = 0;
  cv::Mat albedo_;  // CV_8UC3 RGB, row = y index
  double tex_x0_ = 0, tex_y0_ = 0;
  std::uint32_t seed_ = 0;
};

}  // namespace nadir::sim
