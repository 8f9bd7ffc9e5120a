// Cables: the default diameter, midspan height and sag of a suspended cable,
// a cable lying on the ground resting on it, exact ray hits on the tube, and
// two crossing cables passing one above the other.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "engine/sim/cable.h"
#include "engine/sim/renderer.h"
#include "engine/sim/scene.h"
#include "engine/sim/terrain.h"
#include "engine/sim/world.h"

namespace nadir::sim {
namespace {

const Terrain& ground() {
  static const Terrain t = [] {
    TerrainSpec s;
    s.size_m = {4, 4};
    s.noise_amplitude_m = 0.004;
    s.texel_m = 0.01;
    s.mounds.push_back({{0.5, 0.0}, 0.4, 0.12});  // the ground cable drapes over it
    return Terrain::generate(s, 2);
  }();
  return t;
}

TEST(Cable, SuspendedHeightSagAndDiameter) {
  CableSpec spec;
  EXPECT_DOUBLE_EQ(spec.diameter_m, 0.016);  // the thesis' utility cable
  spec.center_m = {0.2, -0.1};
  spec.bearing_deg = 30;
  spec.height_m = 1.0;
  spec.sag_m = 0.05;
  spec.length_m = 6;
  const Cable c = Cable::build(spec, ground());
  EXPECT_DOUBLE_EQ(c.radius_m(), 0.008);
  EXPECT_TRUE(c.elevated());
  const auto& axis = c.axis();
  const double ground_mid = ground().height_m(0.2, -0.1);
  const auto lowest =
      std::min_element(axis.begin(), axis.end(), [](auto& a, auto& b) { return a.z() < b.z(); });
  EXPECT_NEAR(lowest->z(), ground_mid + 1.0, 1e-9) << "midspan at the given height";
  EXPECT_NEAR((lowest->head<2>() - spec.center_m).norm(), 0.0, 1e-9);
  EXPECT_NEAR(axis.front().z() - lowest->z(), 0.05, 1e-9) << "anchors sag_m higher";
  EXPECT_NEAR(axis.back().z() - lowest->z(), 0.05, 1e-9);
  // Along the bearing (30 deg from north, clockwise), anchor to anchor.
  const Eigen::Vector3d span = axis.back() - axis.front();
  EXPECT_NEAR(span.head<2>().norm(), 6.0, 1e-9);
  EXPECT_NEAR(std::atan2(span.x(), span.y()) * 180 / M_PI, 30.0, 1e-9);

  // A vertical ray through the midspan hits the top of the tube, one radius
  // above the axis; one 9 mm to the side (beyond the radius) misses.
  const Eigen::Vector3d across = bearing_direction(120);  // perpendicular to the cable
  double t = 0;
  Eigen::Vector3d n;
  const Eigen::Vector3d top = *lowest + Eigen::Vector3d(0, 0, 3);
  ASSERT_TRUE(c.intersect(top, {0, 0, -1}, 10, &t, &n));
  EXPECT_NEAR(t, 3 - 0.008, 1e-6);
  EXPECT_GT(n.z(), 0.999);
  EXPECT_FALSE(c.intersect(top + 0.009 * across, {0, 0, -1}, 10, &t, &n));
  ASSERT_TRUE(c.intersect(top + 0.007 * across, {0, 0, -1}, 10, &t, &n));
}

TEST(Cable, GroundCableRestsOnTheTerrain) {
  CableSpec spec;
  spec.center_m = {0.0, 0.0};
  spec.bearing_deg = 90;  // east, over the mound at x = 0.5
  spec.height_m = 0;
  spec.length_m = 3;
  const Cable c = Cable::build(spec, ground());
  EXPECT_FALSE(c.elevated());
  double top = -1;
  for (const Eigen::Vector3d& p : c.axis()) {
    EXPECT_NEAR(p.z(), ground().height_m(p.x(), p.y()) + 0.008, 1e-6);
    top = std::max(top, p.z());
  }
  EXPECT_GT(top, 0.1) << "it follows the mound";
}

TEST(Cable, CrossingCablesPassOneAboveTheOther) {
  Expected<SceneSpec> spec = load_scene("crossing_cables");
  ASSERT_TRUE(spec.ok()) << spec.error().message;
  spec->terrain.size_m = {3, 3};
  Expected<World> w = World::build(*spec);
  ASSERT_TRUE(w.ok()) << w.error().message;
  ASSERT_EQ(w->cables.size(), 2u);
  // Where they cross in plan view, a vertical ray meets the higher one first.
  const CableSpec& a = w->cables[0].spec();
  const CableSpec& b = w->cables[1].spec();
  const Eigen::Vector2d da = bearing_direction(a.bearing_deg).head<2>();
  const Eigen::Vector2d db = bearing_direction(b.bearing_deg).head<2>();
  Eigen::Matrix2d m;
  m << da, -db;
  const Eigen::Vector2d s = m.inverse() * (b.center_m - a.center_m);
  const Eigen::Vector2d x = a.center_m + s[0] * da;
  ASSERT_LT(x.norm(), 1.0) << "they cross inside the view";
  const RayHit hit = cast_ray(*w, {x.x(), x.y(), 3.0}, {0, 0, -1});
  ASSERT_EQ(hit.kind, HitKind::kCable);
  EXPECT_EQ(hit.index, a.height_m > b.height_m ? 0 : 1);
  // A little lower the ray reaches the other cable before the ground.
  const RayHit below = cast_ray(*w, hit.point - Eigen::Vector3d(0, 0, 0.02), {0, 0, -1});
  ASSERT_EQ(below.kind, HitKind::kCable);
  EXPECT_NE(below.index, hit.index);
}

}  // namespace
}  // namespace nadir::sim
