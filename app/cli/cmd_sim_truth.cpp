// nadir-cli sim-truth: the simulator's own truth for a scene, for checking
// what the mission concluded against what is there (issue 10): the ground's
// height field, each cable's axis, the robot's size. Never read by the
// mission itself.
//   DIR/terrain.json  {"origin_m": [x0, y0], "cell_m": c, "rows": R, "cols": C,
//                      "heights": "heights.f32"}
//   DIR/heights.f32   R x C little-endian float32, row-major: the height z (m)
//                     at x = x0 + j c (east), y = y0 + i c (north)
//   DIR/cables.json   {"cables": [{"elevated": b, "radius_m": r,
//                      "points_m": [[x, y, z], ...]}]}, points <= 0.05 m apart
//   DIR/robot.json    {"length_m": L, "width_m": W, "height_m": H}
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/cli/analysis_io.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "engine/common/file_bytes.h"
#include "engine/common/printable_text.h"
#include "engine/sim/scene.h"
#include "engine/sim/world.h"

namespace nadir::cli {
namespace {

constexpr double kMaxCableStepM = 0.05;

struct SimTruthOptions {
  std::string scene = "mission_default";
  std::optional<std::uint32_t> seed;
  std::string out_dir;
};

// The height field at its own spacing, as little-endian float32 bytes.
std::string heights_f32(const sim::Terrain& t, double x0, double y0, double c, int rows, int cols) {
  std::string bytes(std::size_t(rows) * std::size_t(cols) * 4, '\0');
  char* out = bytes.data();
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j, out += 4) {
      const float h = float(t.height_m(x0 + j * c, y0 + i * c));
      std::uint32_t bits;
      std::memcpy(&bits, &h, 4);
      for (int b = 0; b < 4; ++b) out[b] = char((bits >> (8 * b)) & 0xff);  // little-endian
    }
  return bytes;
}

// The cable's axis, each segment split so no two points are over 5 cm apart.
nlohmann::json cable_points(const sim::Cable& cable) {
  nlohmann::json points = nlohmann::json::array();
  const auto& axis = cable.axis();
  for (std::size_t k = 0; k < axis.size(); ++k) {
    if (k > 0) {
      const Eigen::Vector3d a = axis[k - 1], b = axis[k];
      const int steps = int(std::ceil((b - a).norm() / kMaxCableStepM));
      for (int s = 1; s < steps; ++s) {
        const Eigen::Vector3d p = a + (b - a) * (double(s) / steps);
        points.push_back({p.x(), p.y(), p.z()});
      }
    }
    points.push_back({axis[k].x(), axis[k].y(), axis[k].z()});
  }
  return points;
}

int run(const SimTruthOptions& o) {
  Expected<sim::SceneSpec> spec = sim::load_scene(o.scene);
  if (!spec) return fail_bad_input(spec.error().message);
  if (o.seed) spec->seed = *o.seed;
  if (Status st = prepare_out_dir(o.out_dir); !st) return fail_bad_input(st.error().message);
  Expected<sim::World> world = sim::World::build(*spec);
  if (!world) return fail_bad_input(world.error().message);

  const sim::TerrainSpec& ts = world->terrain->spec();
  const double c = ts.cell_m, x0 = -0.5 * ts.size_m.x(), y0 = -0.5 * ts.size_m.y();
  const int cols = int(std::lround(ts.size_m.x() / c)) + 1;
  const int rows = int(std::lround(ts.size_m.y() / c)) + 1;
  const std::string dir = o.out_dir + "/";
  nlohmann::json cables = nlohmann::json::array();
  int elevated = 0;
  for (const sim::Cable& cable : world->cables) {
    elevated += cable.elevated();
    cables.push_back({{"elevated", cable.elevated()},
                      {"radius_m", cable.radius_m()},
                      {"points_m", cable_points(cable)}});
  }
  const Eigen::Vector3d robot = world->robot.spec().size_m;
  const nlohmann::json terrain = {{"origin_m", {x0, y0}},
                                  {"cell_m", c},
                                  {"rows", rows},
                                  {"cols", cols},
                                  {"heights", "heights.f32"}};
  if (Status st = write_file_atomically(dir + "heights.f32",
                                        heights_f32(*world->terrain, x0, y0, c, rows, cols));
      !st)
    return fail_bad_input(st.error().message);
  for (const auto& [name, json] :
       {std::pair<const char*, nlohmann::json>{"terrain.json", terrain},
        {"cables.json", {{"cables", cables}}},
        {"robot.json", {{"length_m", robot.x()}, {"width_m", robot.y()}, {"height_m", robot.z()}}}})
    if (Status st = write_json(dir + name, json); !st) return fail_bad_input(st.error().message);
  std::printf(
      "sim-truth: scene %s seed %u: terrain %d x %d heights every %.3f m, %zu cable(s) (%d "
      "elevated), robot %.2f x %.2f x %.2f m -> %s\n",
      printable_text(o.scene).c_str(), spec->seed, rows, cols, c, world->cables.size(), elevated,
      robot.x(), robot.y(), robot.z(), printable_text(o.out_dir).c_str());
  return kExitOk;
}

const RegisterCommand kRegisterSimTruth{
    "sim-truth", "write the simulator's truth for a scene: terrain heights, cable axes, robot size",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<SimTruthOptions>();
      sub.add_option("--scene", o->scene,
                     "scene name (assets/scenes/NAME.json) or JSON file (default mission_default)");
      sub.add_option_function<std::uint32_t>(
             "--seed", [o](std::uint32_t v) { o->seed = v; }, "seed (overrides the scene's)")
          ->check(unsigned_up_to(UINT32_MAX));
      sub.add_option("--out", o->out_dir, "output directory")->required();
      return [o] { return run(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
