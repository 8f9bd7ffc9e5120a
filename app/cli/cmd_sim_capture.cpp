// nadir-cli sim-capture: renders a simulated scene's stereo pair and nadir
// image, runs the real stereo pipeline on the pair, and writes the ground truth.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/cli/analysis_io.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "engine/cloud/cloud_file.h"
#include "engine/common/file_bytes.h"
#include "engine/common/printable_text.h"
#include "engine/common/stopwatch.h"
#include "engine/image/image_io.h"
#include "engine/sim/renderer.h"
#include "engine/sim/scene.h"
#include "engine/sim/truth.h"
#include "engine/sim/world.h"
#include "engine/stereo/stereo_calibration.h"
#include "engine/stereo/stereo_pipeline.h"

namespace nadir::cli {
namespace {

using nlohmann::json;

struct SimCaptureOptions {
  std::string scene = "mission_default";
  std::optional<std::uint32_t> seed;
  std::optional<double> yaw_deg;
  std::string out_dir;
  int threads = 2;
};

json pose_json(const sim::CameraPose& p) {
  json r = json::array();
  for (int i = 0; i < 3; ++i)
    r.push_back({p.world_from_camera(i, 0), p.world_from_camera(i, 1), p.world_from_camera(i, 2)});
  return {{"position_m", {p.position_m.x(), p.position_m.y(), p.position_m.z()}},
          {"world_from_camera", r}};
}

json pinhole_json(const sim::Pinhole& c) {
  return {{"width_px", c.width_px},
          {"height_px", c.height_px},
          {"f_px", c.f_px},
          {"cx_px", c.cx_px},
          {"cy_px", c.cy_px}};
}

// A disparity range covering the scene's depths, from the ground to the
// highest cable or the hanging robot.
StereoParams stereo_params_for_scene(const sim::World& world, const StereoCalibration& calib,
                                     const sim::StereoFrame& stereo) {
  double top_m = world.terrain->max_height_m();
  for (const sim::Cable& c : world.cables)
    for (const Eigen::Vector3d& p : c.axis()) top_m = std::max(top_m, p.z());
  if (world.robot.state() != sim::RobotState::kStowed)
    top_m = std::max(top_m, world.robot.tag_center_world().z());
  const double altitude = stereo.uav_pose.position_m.z();
  const double near_m = std::max(0.2, 0.9 * (altitude - top_m));
  const double far_m = 1.1 * (altitude - world.terrain->min_height_m());
  return stereo_params_for_depth_range(calib, near_m, far_m);
}

// truth.json: the scene, the poses, the cables as the left camera sees them.
json truth_json(const sim::World& world, const sim::StereoFrame& stereo,
                const sim::NadirFrame& nadir, const StereoParams& params, int& inside) {
  json truth;
  truth["scene"] = sim::scene_to_json(world.spec);
  const sim::UavPose& u = stereo.uav_pose;
  truth["uav_pose"] = {{"position_m", {u.position_m.x(), u.position_m.y(), u.position_m.z()}},
                       {"yaw_deg", u.yaw_deg},
                       {"pitch_deg", u.pitch_deg},
                       {"roll_deg", u.roll_deg}};
  truth["cameras"] = {
      {"left", pose_json(stereo.left_pose)},
      {"right", pose_json(stereo.right_pose)},
      {"nadir", pose_json(nadir.pose)},
      {"stereo_intrinsics", pinhole_json(stereo.camera)},
      {"nadir_intrinsics", pinhole_json(nadir.camera)},
      {"frames",
       "world X east, Y north, Z up; camera x right, y down, z forward; world_from_camera "
       "columns are the camera axes in world; orientation_deg from +column towards +row in "
       "[0,180)"}};
  const sim::RayHit centre =
      sim::cast_ray(world, stereo.left_pose.position_m,
                    (stereo.left_pose.world_from_camera *
                     stereo.camera.ray(stereo.camera.cx_px, stereo.camera.cy_px))
                        .normalized());
  truth["ground_distance_m"] = centre.t;  // along the left optical axis (level: = depth)
  truth["stereo_params"] = {{"min_disparity_px", params.min_disparity_px},
                            {"num_disparities", params.num_disparities}};
  truth["cables"] = json::array();
  for (const sim::CableTruth& c : sim::cable_truth(world, stereo.camera, stereo.left_pose)) {
    inside += c.inside;
    truth["cables"].push_back({{"index", c.index},
                               {"orientation_deg", c.orientation_deg},
                               {"distance_m", c.distance_m},
                               {"elevated", c.elevated},
                               {"inside", c.inside},
                               {"visible_length_px", c.visible_length_px},
                               {"nearest_px", {c.nearest_px.x(), c.nearest_px.y()}},
                               {"bearing_deg", c.bearing_deg}});
  }
  if (world.robot.state() != sim::RobotState::kStowed) {
    const Eigen::Vector3d t = world.robot.tag_center_world();
    truth["robot"] = {{"tag_center_m", {t.x(), t.y(), t.z()}},
                      {"heading_deg", world.robot.pose().heading_deg},
                      {"tilt_deg", world.robot.pose().tilt_deg}};
  }
  return truth;
}

int run(const SimCaptureOptions& opt) {
  Expected<sim::SceneSpec> spec = sim::load_scene(opt.scene);
  if (!spec) return fail_bad_input(spec.error().message);
  if (opt.seed) spec->seed = *opt.seed;
  if (opt.yaw_deg) spec->uav.yaw_deg = *opt.yaw_deg;
  // Fail before the seconds of rendering, not after, when nothing can be
  // written there.
  if (Status st = prepare_out_dir(opt.out_dir); !st) return fail_bad_input(st.error().message);

  Expected<sim::World> world = sim::World::build(*spec);
  if (!world) return fail_bad_input(world.error().message);
  sim::RenderOptions ro;
  ro.threads = opt.threads;
  Stopwatch sw;
  const sim::StereoFrame stereo = sim::render_stereo(*world, ro);
  const double stereo_ms = sw.elapsed_ms();
  sw.restart();
  const sim::NadirFrame nadir = sim::render_nadir(*world, ro);
  const double nadir_ms = sw.elapsed_ms();

  // The real pipeline, with the ideal calibration of the simulated rig and
  // a disparity range covering the scene's depths (ground to highest cable).
  const sim::SceneSpec& s = world->spec;
  const StereoCalibration calib = make_ideal_stereo_rig(s.stereo.width_px, s.stereo.height_px,
                                                        s.stereo.hfov_deg, s.stereo.baseline_m);
  const StereoParams params = stereo_params_for_scene(*world, calib, stereo);
  const StereoPipeline pipeline(calib, params);
  if (!pipeline.status()) return fail_internal(pipeline.status().error().message);
  StereoTimings timings;
  Expected<PointCloud> cloud = pipeline.compute(stereo.left, stereo.right, &timings);
  if (!cloud) return fail_internal(cloud.error().message);
  cloud->time = "sim-seed-" + std::to_string(s.seed) + "-t" + std::to_string(world->uav.time_s());

  const std::string dir = opt.out_dir + "/";
  for (const auto& [name, image] :
       {std::pair<std::string, const cv::Mat*>{"left.png", &stereo.left},
        {"right.png", &stereo.right},
        {"nadir.png", &nadir.image}})
    if (Status st = write_png(dir + name, *image); !st) return fail_bad_input(st.error().message);
  for (const char* name : {"cloud.ppm", "cloud.ply"})
    if (Status st = save_cloud(dir + name, *cloud); !st) return fail_bad_input(st.error().message);

  int inside = 0;
  const json truth = truth_json(*world, stereo, nadir, params, inside);
  if (Status st = write_json(dir + "truth.json", truth, 2); !st)
    return fail_bad_input(st.error().message);

  std::printf(
      "sim-capture: scene %s seed %u yaw %.1f deg, %zu cables (%d in view); render stereo "
      "%.0f ms, nadir %.0f ms; stereo %zu points (%.1f %%, disparities %d+%d) in %.0f ms "
      "-> %s\n",
      s.name.c_str(), s.seed, stereo.uav_pose.yaw_deg, world->cables.size(), inside, stereo_ms,
      nadir_ms, cloud->points.size(), 100.0 * cloud->density(), params.min_disparity_px,
      params.num_disparities, timings.total_ms, printable_text(opt.out_dir).c_str());
  return kExitOk;
}

const RegisterCommand kRegisterSimCapture{
    "sim-capture",
    "render a simulated scene (stereo pair, nadir image), run stereo, write truth.json",
    [](CLI::App& sub) -> std::function<int()> {
      auto opt = std::make_shared<SimCaptureOptions>();
      sub.add_option("--scene", opt->scene,
                     "scene name (assets/scenes/NAME.json) or JSON file (default mission_default)");
      sub.add_option_function<std::uint32_t>(
             "--seed", [opt](std::uint32_t v) { opt->seed = v; }, "seed (overrides the scene's)")
          ->check(unsigned_up_to(UINT32_MAX));
      sub.add_option_function<double>(
             "--yaw-deg", [opt](double v) { opt->yaw_deg = v; }, "UAV yaw, degrees from north")
          ->check(finite_in(-360, 360));
      sub.add_option("--out", opt->out_dir, "output directory")->required();
      sub.add_option("--threads", opt->threads, "render threads (output is identical for any)")
          ->check(CLI::Range(1, 16));
      return [opt] { return run(*opt); };
    }};

}  // namespace
}  // namespace nadir::cli
