// Scene files: every shipped scene loads and round-trips through JSON;
// malformed scenes fail with messages naming the file and the field; the
// default mission scene draws its cables from the seed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/sim/asset_dir.h"
#include "engine/sim/scene.h"

namespace nadir::sim {
namespace {

const char* const kShipped[] = {"mission_default", "flat_no_cables", "pallet_site",
                                "crossing_cables", "ground_cable",   "cable_parallel"};

TEST(Scene, AssetDirFound) {
  const std::string dir = nadir_asset_dir();
  ASSERT_FALSE(dir.empty());
  EXPECT_TRUE(std::filesystem::exists(dir + "/scenes/mission_default.json"));
}

TEST(Scene, ShippedScenesLoadAndRoundTrip) {
  for (const char* name : kShipped) {
    Expected<SceneSpec> s = load_scene(name);
    ASSERT_TRUE(s.ok()) << s.error().message;
    EXPECT_EQ(s->name, name);
    const nlohmann::json j = scene_to_json(*s);
    Expected<SceneSpec> back = parse_scene(j.dump(), "roundtrip");
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(scene_to_json(*back), j) << name;
  }
}

TEST(Scene, ImageOrientationKeySetsBearing) {
  Expected<SceneSpec> s = parse_scene(
      R"({"uav": {"yaw_deg": 30}, "cables": [{"image_orientation_deg": 0}]})", "t.json");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_NEAR(s->cables[0].bearing_deg, 120.0, 1e-9);  // (b - 30 + 90) mod 180 = 0
}

TEST(Scene, MissingFile) {
  Expected<SceneSpec> s = load_scene("/nonexistent/dir/x.json");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("/nonexistent/dir/x.json"), std::string::npos);
  Expected<SceneSpec> u = load_scene("no_such_scene");
  ASSERT_FALSE(u.ok());
  EXPECT_NE(u.error().message.find("unknown scene"), std::string::npos);
}

TEST(Scene, BadJsonReportsLine) {
  Expected<SceneSpec> s = parse_scene("{\n  \"name\": \"x\",\n  \"seed\": ,\n}\n", "scenes/x.json");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message.rfind("scenes/x.json: ", 0), 0u) << s.error().message;
  EXPECT_NE(s.error().message.find("line 3"), std::string::npos) << s.error().message;
}

TEST(Scene, WrongTypesNameTheField) {
  struct Case {
    const char* json;
    const char* expect;
  };
  const Case cases[] = {
      {R"({"cables": [{}, {"height_m": "high"}]})",
       "scenes/x.json: cables[1].height_m: expected a number"},
      {R"({"terrain": {"blocks": [{"center_m": [1]}]}})",
       "terrain.blocks[0].center_m: expected an array of 2"},
      {R"({"uav": {"altitude_m": -2}})", "uav.altitude_m: must be positive"},
      {R"({"robot": {"state": "flying"}})", "robot.state: expected"},
      {R"({"seed": 1.5})", "seed: expected an integer"},
      {R"({"lighting": {"shadow": true}})", "lighting.shadow: unknown key"},
      {R"([1, 2])", "expected an object"},
      {R"({"stereo": {"width_px": 4}})", "stereo.width_px: must be in"},
  };
  for (const Case& c : cases) {
    Expected<SceneSpec> s = parse_scene(c.json, "scenes/x.json");
    ASSERT_FALSE(s.ok()) << c.json;
    EXPECT_NE(s.error().message.find(c.expect), std::string::npos)
        << "got: " << s.error().message << "\nwant: " << c.expect;
  }
}

TEST(Scene, MissionDefaultCablesVaryWithSeed) {
  Expected<SceneSpec> s = load_scene("mission_default");
  ASSERT_TRUE(s.ok());
  ASSERT_TRUE(s->random_cables.has_value());
  SceneSpec a = *s, b = *s;
  a.seed = 1;
  b.seed = 2;
  const SceneSpec ra = resolve_scene(a), ra2 = resolve_scene(a), rb = resolve_scene(b);
  ASSERT_FALSE(ra.cables.empty());
  EXPECT_EQ(scene_to_json(ra), scene_to_json(ra2));
  EXPECT_NE(scene_to_json(ra)["cables"], scene_to_json(rb)["cables"]);
  // The first cable always crosses the flat ground beside the pallet.
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    SceneSpec c = *s;
    c.seed = seed;
    const SceneSpec r = resolve_scene(c);
    ASSERT_GE(r.cables.size(), 1u);
    EXPECT_LE((r.cables[0].center_m - s->random_cables->cross_center_m).norm(),
              s->random_cables->cross_radius_m + 1e-9);
    EXPECT_GT(r.cables[0].height_m, 0.0);
  }
}

}  // namespace
}  // namespace nadir::sim
