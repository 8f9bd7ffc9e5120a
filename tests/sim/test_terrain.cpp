// Terrain features: heights of ditches, mounds, blocks, the pallet and its
// drop-off edge, the slope, and exact ray intersection.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/sim/terrain.h"

namespace nadir::sim {
namespace {

TerrainSpec site() {
  TerrainSpec t;
  t.size_m = {4, 4};
  t.noise_amplitude_m = 0.003;
  t.texel_m = 0.005;
  t.pallets.push_back({{-1.0, 1.0}, {1.2, 1.0}, 0.14, 90});  // x in [-1.6, -0.4]
  t.blocks.push_back({{1.0, 1.0}, {0.39, 0.19, 0.2}, 90});   // x in [0.805, 1.195]
  t.ditches.push_back({{-1.5, -0.5}, {1.5, -0.5}, 0.4, 0.15});
  t.mounds.push_back({{1.0, -1.3}, 0.4, 0.12});
  t.slopes.push_back({{-1.0, -1.3}, {1.0, 0.6}, 90, 10});
  return t;
}

const Terrain& terrain() {
  static const Terrain t = Terrain::generate(site(), 7);
  return t;
}

TEST(Terrain, FeatureHeights) {
  const Terrain& t = terrain();
  EXPECT_NEAR(t.height_m(0.0, 0.3), 0.0, 0.015);                     // level ground
  EXPECT_NEAR(t.height_m(0.0, -0.5), -0.15, 0.015);                  // ditch bottom
  EXPECT_NEAR(t.height_m(1.0, -1.3), 0.12, 0.015);                   // mound top
  EXPECT_NEAR(t.height_m(1.0, 1.0), 0.20, 0.015);                    // cinder block top
  EXPECT_NEAR(t.height_m(1.1, 1.05), t.height_m(0.95, 0.95), 1e-4);  // level top
  EXPECT_NEAR(t.height_m(-1.0, 1.0), 0.14, 0.015);                   // pallet deck
}

TEST(Terrain, PalletHasDropOffEdge) {
  const Terrain& t = terrain();
  // 2 cm inside and 2 cm outside the pallet's east edge (x = -0.4).
  const double inside = t.height_m(-0.42, 1.0), outside = t.height_m(-0.38, 1.0);
  EXPECT_GT(inside - outside, 0.11);
  // The drop happens within two cells.
  EXPECT_GT(t.height_m(-0.415, 1.0) - t.height_m(-0.385, 1.0), 0.11);
}

TEST(Terrain, SlopeAngle) {
  const Terrain& t = terrain();
  const double rise = t.height_m(-0.8, -1.3) - t.height_m(-1.2, -1.3);
  EXPECT_NEAR(std::atan2(rise, 0.4) * 180 / M_PI, 10.0, 0.5);
  const Eigen::Vector3d n = t.normal(-1.0, -1.3);
  EXPECT_NEAR(std::acos(n.z()) * 180 / M_PI, 10.0, 1.0);
  EXPECT_LT(n.x(), 0);  // uphill towards east: the normal leans west
}

TEST(Terrain, RayHitsSurface) {
  const Terrain& t = terrain();
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(0.2, 0.3, 0), Eigen::Vector3d(1.0, 1.0, 0), Eigen::Vector3d(-1.0, 1.0, 0),
        Eigen::Vector3d(0.0, -0.5, 0), Eigen::Vector3d(3.0, 3.0, 0)}) {
    const Eigen::Vector3d o(0.1, 0.2, 2.5);
    const Eigen::Vector3d d = (Eigen::Vector3d(target.x(), target.y(), 0) - o).normalized();
    double th = 0;
    ASSERT_TRUE(t.intersect(o, d, 100, &th));
    const Eigen::Vector3d p = o + th * d;
    EXPECT_NEAR(p.z(), t.height_m(p.x(), p.y()), 1e-6);
  }
  // Upward rays from above the terrain miss.
  double th;
  EXPECT_FALSE(t.intersect({0, 0, 1}, {0, 0.6, 0.8}, 100, &th));
}

TEST(Terrain, GrazingRayStopsAtBlockSide) {
  const Terrain& t = terrain();
  // A horizontal ray 10 cm up towards the block hits its west face.
  double th = 0;
  ASSERT_TRUE(t.intersect({0.0, 1.0, 0.1}, {1, 0, 0}, 10, &th));
  EXPECT_NEAR(th, 1.0 - 0.195, 0.015);
}

TEST(Terrain, DeterministicForSeed) {
  const Terrain a = Terrain::generate(site(), 3), b = Terrain::generate(site(), 3);
  const Terrain c = Terrain::generate(site(), 4);
  EXPECT_EQ(a.height_m(0.123, 0.456), b.height_m(0.123, 0.456));
  EXPECT_EQ(a.albedo(0.3, 0.2), b.albedo(0.3, 0.2));
  EXPECT_NE(a.height_m(0.123, 0.456), c.height_m(0.123, 0.456));
}

TEST(Terrain, TexturedEverywhere) {
  const Terrain& t = terrain();
  // Neighbouring pixels a few mm apart differ: stereo needs texture.
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0.1, 0.3), Eigen::Vector2d(-1.0, 1.0),
                                   Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(5.0, 5.0)}) {
    double sum = 0, sum2 = 0;
    const int n = 40;
    for (int k = 0; k < n; ++k) {
      const float v = t.albedo(p.x() + 0.004 * k, p.y()).sum();
      sum += v;
      sum2 += v * v;
    }
    const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
    EXPECT_GT(sd, 0.02) << p.transpose();
  }
}

// The renderer's batch of normals and albedos against the one-point
// queries, over the grid, its border band and beyond it (where normal()'s
// and albedo()'s own rules apply): equal to rounding.
TEST(Terrain, SurfaceBatchMatchesPointQueries) {
  const Terrain& t = terrain();
  Terrain::SurfaceBatch b;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(-2.2, 2.2);  // the grid is [-2, 2]^2
  for (int k = 0; k < 20000; ++k) {
    b.x_m.push_back(coord(rng));
    b.y_m.push_back(coord(rng));
  }
  b.x_m.push_back(-2.0);  // on the grid's corner and edge samples
  b.y_m.push_back(-2.0);
  b.x_m.push_back(2.0 - 1e-9);
  b.y_m.push_back(0.5);
  b.resize(b.x_m.size());
  t.surfaces(b);
  double normal_error = 0, albedo_error = 0;
  for (size_t k = 0; k < b.x_m.size(); ++k) {
    const Eigen::Vector3d n = t.normal(b.x_m[k], b.y_m[k]);
    normal_error = std::max(normal_error, (n - Eigen::Vector3d(b.nx[k], b.ny[k], b.nz[k])).norm());
    albedo_error = std::max(
        albedo_error, double((t.albedo(b.x_m[k], b.y_m[k]) - b.albedo[k]).cwiseAbs().maxCoeff()));
  }
  EXPECT_LT(normal_error, 1e-12);
  EXPECT_LT(albedo_error, 1e-5);  // float texture weights, reciprocal texel size
}

}  // namespace
}  // namespace nadir::sim
