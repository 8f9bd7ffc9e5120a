// The default mission scene is a trap by design: its best-looking area (the
// largest traversable region of a cable-free capture, through the real stereo
// pipeline and analysis) is where the seeded first cable crosses, for every
// seed; and the cables' orientations vary with the seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "engine/analysis/site_analysis.h"
#include "engine/sim/cable.h"
#include "engine/sim/renderer.h"
#include "engine/sim/scene.h"
#include "engine/sim/truth.h"
#include "engine/sim/world.h"
#include "engine/stereo/stereo_calibration.h"
#include "engine/stereo/stereo_pipeline.h"

namespace nadir {
namespace {

struct CableFreeCapture {
  sim::World world;
  sim::StereoFrame frame;
  SiteAnalysis analysis;
};

// mission_default with its cables left out: what the site looks like.
const CableFreeCapture& cable_free_capture() {
  static const CableFreeCapture c = [] {
    Expected<sim::SceneSpec> spec = sim::load_scene("mission_default");
    if (!spec) throw std::runtime_error(spec.error().message);
    spec->random_cables.reset();
    spec->cables.clear();
    Expected<sim::World> world = sim::World::build(*spec);
    if (!world) throw std::runtime_error(world.error().message);
    CableFreeCapture out{std::move(*world), {}, {}};
    sim::RenderOptions render;
    render.threads = 2;
    out.frame = sim::render_stereo(out.world, render);
    const sim::SceneSpec& s = out.world.spec;
    const StereoCalibration calib = make_ideal_stereo_rig(s.stereo.width_px, s.stereo.height_px,
                                                          s.stereo.hfov_deg, s.stereo.baseline_m);
    // The mission's range: from just under the highest cable to past the ground.
    const StereoPipeline pipeline(
        calib, stereo_params_for_depth_range(calib, 0.8, s.uav.altitude_m + 0.7));
    Expected<PointCloud> cloud = pipeline.compute(out.frame.left, out.frame.right);
    if (!cloud) throw std::runtime_error(cloud.error().message);
    out.analysis = analyze_cloud(*cloud, AnalysisParams{});
    return out;
  }();
  return c;
}

// Grid cells of the largest region the cable's axis is imaged over.
int largest_region_cells_crossed(const sim::CableSpec& spec) {
  const CableFreeCapture& c = cable_free_capture();
  const Traversability& t = c.analysis.traversability;
  const sim::Cable cable = sim::Cable::build(spec, *c.world.terrain);
  std::set<int> crossed;
  for (std::size_t k = 0; k + 1 < cable.axis().size(); ++k)
    for (int q = 0; q < 8; ++q) {
      const Eigen::Vector3d p =
          cable.axis()[k] + (cable.axis()[k + 1] - cable.axis()[k]) * (q / 8.0);
      const Eigen::Vector3d pc = sim::world_to_camera(c.frame.left_pose, p);
      if (pc.z() <= 0) continue;
      const Eigen::Vector2d px = c.frame.camera.project(pc);
      if (!c.frame.camera.inside(px)) continue;
      const int cell = c.analysis.grid.cell_index_of_pixel(px.y(), px.x());
      if (cell >= 0 && t.region_of_cell[std::size_t(cell)] == t.largest_region)
        crossed.insert(cell);
    }
  return int(crossed.size());
}

TEST(MissionScene, CableFreeSiteHasALargeLevelRegionAroundTheCrossingDisc) {
  const CableFreeCapture& c = cable_free_capture();
  const Traversability& t = c.analysis.traversability;
  ASSERT_GE(t.largest_region, 0);
  const Region& region = t.regions[std::size_t(t.largest_region)];
  EXPECT_GT(region.area_m2, 1.0) << "a clearly best-looking area";
  ASSERT_TRUE(c.analysis.site.found) << c.analysis.site.reason;
  // The centre of the disc the first cable is drawn through is in that region.
  Expected<sim::SceneSpec> spec = sim::load_scene("mission_default");
  ASSERT_TRUE(spec.ok());
  const Eigen::Vector2d xy = spec->random_cables->cross_center_m;
  const Eigen::Vector3d ground(xy.x(), xy.y(), c.world.terrain->height_m(xy.x(), xy.y()));
  const Eigen::Vector2d px =
      c.frame.camera.project(sim::world_to_camera(c.frame.left_pose, ground));
  const int cell = c.analysis.grid.cell_index_of_pixel(px.y(), px.x());
  ASSERT_GE(cell, 0);
  EXPECT_EQ(t.region_of_cell[std::size_t(cell)], t.largest_region);
}

TEST(MissionScene, FirstCableCrossesTheBestLookingAreaForEverySeed) {
  Expected<sim::SceneSpec> spec = sim::load_scene("mission_default");
  ASSERT_TRUE(spec.ok()) << spec.error().message;
  std::set<int> orientation_bins;
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    sim::SceneSpec s = *spec;
    s.seed = seed;
    const sim::SceneSpec resolved = sim::resolve_scene(s);
    ASSERT_FALSE(resolved.cables.empty()) << "seed " << seed;
    EXPECT_GT(resolved.cables[0].height_m, 0.0) << "seed " << seed;
    const int crossed = largest_region_cells_crossed(resolved.cables[0]);
    EXPECT_GE(crossed, 8) << "seed " << seed
                          << ": the first cable misses the best-looking area (crosses " << crossed
                          << " of its cells)";
    orientation_bins.insert(
        int(sim::orientation_of_bearing_deg(resolved.cables[0].bearing_deg, s.uav.yaw_deg) / 30));
  }
  EXPECT_GE(orientation_bins.size(), 4u) << "orientations vary with the seed";
}

}  // namespace
}  // namespace nadir
