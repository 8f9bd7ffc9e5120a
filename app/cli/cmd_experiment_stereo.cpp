// nadir-cli experiment-stereo: matcher settings side by side, measured on the
// simulator's truth (ground and cable pixels, the left band apart, tuning and
// held-out seeds reported separately) and on the real Middlebury Aloe pair.
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <sstream>

#include "app/cli/analysis_io.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "engine/common/printable_text.h"
#include "engine/experiments/stereo_truth.h"
#include "engine/image/image_io.h"
#include "engine/sim/renderer.h"
#include "engine/stereo/disparity_eval.h"
#include "engine/stereo/stereo_settings.h"

namespace nadir::cli {
namespace {

using nlohmann::json;

struct Options {
  std::string scenes = "mission_default,pallet_site,crossing_cables,cable_parallel,flat_no_cables";
  std::string tune_seeds = "1-4", held_out_seeds = "101-104";
  std::string settings = "before,chosen";
  std::string aloe_dir = "/usr/share/doc/opencv-doc/examples/data";
  std::string json_out;
  int step_px = 2;
};

double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

Expected<std::vector<std::uint32_t>> parse_seeds(const std::string& text, const char* option) {
  std::vector<std::uint32_t> seeds;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    unsigned a = 0, b = 0;
    char dash = 0, extra = 0;
    const int n = std::sscanf(part.c_str(), "%u%c%u%c", &a, &dash, &b, &extra);
    if (n == 1) {
      seeds.push_back(a);
    } else if (n == 3 && dash == '-' && b >= a && b - a < 1000) {
      for (unsigned s = a; s <= b; ++s) seeds.push_back(s);
    } else {
      return Error{std::string(option) + " '" + text + "': expected seeds like 1-4,7"};
    }
  }
  return seeds;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) out.push_back(part);
  return out;
}

struct SettingResult {
  NamedStereoSettings setting;
  StereoTruthScores tune, held_out;
  double tune_cpu_ms = 0, held_out_cpu_ms = 0;
  int tune_captures = 0, held_out_captures = 0;
  std::optional<DisparityScores> aloe;
};

// One capture of one scene: render, truth, every setting matched and scored.
Status run_capture(const std::string& scene, std::uint32_t seed, bool held_out, int step_px,
                   std::vector<SettingResult>& results) {
  Expected<sim::SceneSpec> spec = sim::load_scene(scene);
  if (!spec) return spec.error();
  spec->seed = seed;
  // Both capture yaws of a mission: odd seeds as the first view, even ones
  // turned by 45 degrees.
  spec->uav.yaw_deg += seed % 2 ? 0.0 : 45.0;
  Expected<sim::World> world = sim::World::build(*spec);
  if (!world) return world.error();
  sim::RenderOptions ro;
  ro.threads = 2;
  const sim::StereoFrame frame = sim::render_stereo(*world, ro);
  const StereoTruth truth = render_stereo_truth(*world, frame, step_px);
  const sim::StereoRigSpec& rig = world->spec.stereo;
  const StereoCalibration calib =
      make_ideal_stereo_rig(rig.width_px, rig.height_px, rig.hfov_deg, rig.baseline_m);
  for (SettingResult& r : results) {
    const StereoParams params = mission_stereo_params(calib, world->spec.uav.altitude_m, r.setting);
    const StereoPipeline pipeline(calib, params);
    const double t0 = cpu_ms();
    Expected<PointCloud> cloud = pipeline.compute(frame.left, frame.right);
    const double ms = cpu_ms() - t0;
    if (!cloud) return cloud.error();
    const StereoTruthScores s =
        score_against_truth(*cloud, truth, calib.K1.at<double>(0, 0), rig.baseline_m,
                            params.min_disparity_px + params.num_disparities);
    (held_out ? r.held_out : r.tune) += s;
    (held_out ? r.held_out_cpu_ms : r.tune_cpu_ms) += ms;
    ++(held_out ? r.held_out_captures : r.tune_captures);
  }
  if (isatty(STDERR_FILENO))
    std::fprintf(stderr, "  %s seed %u%s done\n", printable_text(scene).c_str(), seed,
                 held_out ? " (held out)" : "");
  return Ok{};
}

// The Aloe pair with each setting's matcher (range from the ground truth).
// Its absence (no opencv-doc) is said in the report, never an error.
void run_aloe(const std::string& dir, std::vector<SettingResult>& results,
              std::optional<DisparityScores>& opencv, std::string& why_not) {
  auto lf = read_image(dir + "/aloeL.jpg", ImageColor::Bgr);
  auto rf = read_image(dir + "/aloeR.jpg", ImageColor::Bgr);
  auto gf = read_image(dir + "/aloeGT.png", ImageColor::GrayKeepDepth);
  for (const auto* f : {&lf, &rf, &gf})
    if (!*f) {
      why_not = printable_text(f->error().message) + " (install opencv-doc, or give --aloe DIR)";
      return;
    }
  const cv::Mat &l = lf->image, &r = rf->image, &gt = gf->image;
  if (Status s = check_ground_truth(gt, l.size(), "aloeGT.png"); !s || r.size() != l.size()) {
    why_not = s ? std::string("aloeR.jpg: not the size of aloeL.jpg") : s.error().message;
    return;
  }
  const int num = disparities_for_ground_truth(gt, 1.0);
  if (auto s = score_disparity(opencv_sample_sgbm_disparity(l, r, num), gt, 1.0)) opencv = *s;
  for (SettingResult& res : results) {
    StereoParams p = res.setting.params;
    p.min_disparity_px = 0;
    p.num_disparities = num;
    p.max_depth_m = 1e9;
    auto d = nadir_rectified_disparity(l, r, p);
    if (!d) continue;
    if (auto s = score_disparity(*d, gt, 1.0)) res.aloe = *s;
  }
}

void print_row(std::FILE* out, const char* name, const char* set, const StereoTruthScores& s,
               double cpu, const std::optional<DisparityScores>& aloe) {
  std::fprintf(out, "%-18s %-8s %6.1f %6.1f %6.1f %6.1f %6.2f %6.2f %6.2f %6.1f %6.1f %6.1f %6.1f",
               name, set, 100 * s.ground_density(), 100 * s.ground_matchable_density(),
               100 * s.band_density(), 100 * s.band_matchable_density(), 100 * s.bad1(),
               100 * s.gross(), 100 * s.band_gross(), s.mae_mm(), 100 * s.cable_recall(),
               100 * s.band_cable_recall(), cpu);
  if (aloe)
    std::fprintf(out, " | %5.2f %5.2f %5.2f %5.1f", 100 * aloe->bad1, 100 * aloe->bad2,
                 aloe->mae_px, 100 * aloe->density);
  std::fprintf(out, "\n");
}

json scores_json(const StereoTruthScores& s, double cpu_ms_per_capture) {
  return {{"ground_density", s.ground_density()},
          {"ground_matchable_density", s.ground_matchable_density()},
          {"band_density", s.band_density()},
          {"band_matchable_density", s.band_matchable_density()},
          {"ground_bad1", s.bad1()},
          {"ground_gross", s.gross()},
          {"band_gross", s.band_gross()},
          {"ground_mae_mm", s.mae_mm()},
          {"cable_recall", s.cable_recall()},
          {"band_cable_recall", s.band_cable_recall()},
          {"stereo_cpu_ms", cpu_ms_per_capture}};
}

void report(std::FILE* out, const std::vector<SettingResult>& results,
            const std::optional<DisparityScores>& opencv, const std::string& no_aloe,
            const Options& o) {
  std::fprintf(out,
               "\nSimulator truth (scenes %s; tuning seeds %s, held-out %s; every %d px):\n"
               "ground %%: share of ground pixels with a point (all / both cameras see), band "
               "alone; bad1: |disparity error| > 1 px; gross: depth error > 5 cm (bandgr: in the "
               "band); cable %%: cable "
               "pixels with a point within 5 cm | Aloe (Middlebury, real): bad1 bad2 %% mae_px "
               "density %%\n",
               printable_text(o.scenes).c_str(), printable_text(o.tune_seeds).c_str(),
               printable_text(o.held_out_seeds).c_str(), o.step_px);
  std::fprintf(out, "%-18s %-8s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s | %s\n", "setting",
               "seeds", "ground", "visib", "band", "bandvi", "bad1", "gross", "bandgr", "mae_mm",
               "cable", "bandcb", "cpu_ms", "aloe bad1 bad2 mae density");
  for (const SettingResult& r : results) {
    print_row(out, r.setting.name.c_str(), "tuning", r.tune,
              r.tune_cpu_ms / std::max(1, r.tune_captures), r.aloe);
    print_row(out, r.setting.name.c_str(), "held-out", r.held_out,
              r.held_out_cpu_ms / std::max(1, r.held_out_captures), std::nullopt);
  }
  if (opencv)
    std::fprintf(out,
                 "OpenCV StereoSGBM, sample defaults, on Aloe: bad1 %.2f bad2 %.2f %%, mae %.2f "
                 "px, density %.1f %%\n",
                 100 * opencv->bad1, 100 * opencv->bad2, opencv->mae_px, 100 * opencv->density);
  if (!opencv) std::fprintf(out, "Aloe not measured: %s\n", no_aloe.c_str());
  std::fprintf(out, "settings:\n");
  for (const SettingResult& r : results)
    std::fprintf(out, "  %-18s %s\n", r.setting.name.c_str(), r.setting.spec.c_str());
}

int run(const Options& o) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  auto tune = parse_seeds(o.tune_seeds, "--seeds");
  if (!tune) return fail_bad_input(tune.error().message);
  auto held = parse_seeds(o.held_out_seeds, "--held-out");
  if (!held) return fail_bad_input(held.error().message);
  if (Status s = check_output_paths({o.json_out}); !s) return fail_bad_input(s.error().message);
  std::vector<SettingResult> results;
  for (const std::string& name : split(o.settings)) {
    auto s = parse_stereo_settings(name);
    if (!s) return fail_bad_input("--settings: " + s.error().message);
    results.push_back({*s, {}, {}, 0, 0, 0, 0, std::nullopt});
  }
  for (const std::string& scene : split(o.scenes)) {
    for (std::uint32_t seed : *tune)
      if (Status st = run_capture(scene, seed, false, o.step_px, results); !st)
        return fail_bad_input(st.error().message);
    for (std::uint32_t seed : *held)
      if (Status st = run_capture(scene, seed, true, o.step_px, results); !st)
        return fail_bad_input(st.error().message);
  }
  std::optional<DisparityScores> opencv;
  std::string no_aloe;
  run_aloe(o.aloe_dir, results, opencv, no_aloe);
  if (!o.json_out.empty()) {
    json j = json::array();
    for (const SettingResult& r : results) {
      json row = {{"setting", r.setting.name},
                  {"spec", r.setting.spec},
                  {"tuning", scores_json(r.tune, r.tune_cpu_ms / std::max(1, r.tune_captures))},
                  {"held_out",
                   scores_json(r.held_out, r.held_out_cpu_ms / std::max(1, r.held_out_captures))}};
      if (r.aloe)
        row["aloe"] = {{"bad1", r.aloe->bad1},
                       {"bad2", r.aloe->bad2},
                       {"mae_px", r.aloe->mae_px},
                       {"density", r.aloe->density}};
      j.push_back(row);
    }
    if (Status s = write_json(o.json_out, j); !s) return fail_bad_input(s.error().message);
  }
  // The table once the JSON is written; with --json - the JSON owns stdout.
  if (o.json_out != "-") report(stdout, results, opencv, no_aloe, o);
  return kExitOk;
}

const RegisterCommand kRegister{
    "experiment-stereo",
    "matcher settings against the simulator's truth and the Middlebury Aloe pair",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<Options>();
      sub.add_option("--scenes", o->scenes, "comma-separated scene names or files");
      sub.add_option("--seeds", o->tune_seeds, "tuning seeds, e.g. 1-4 (default 1-4)");
      sub.add_option("--held-out", o->held_out_seeds, "held-out seeds (default 101-104)");
      sub.add_option(
          "--settings", o->settings,
          "comma-separated settings: names (before, chosen, chessboard) and/or "
          "'mode=3way;band=1;p2=32;speckle=100;block=5;uniq=10' (default before,chosen)");
      sub.add_option("--aloe", o->aloe_dir, "folder with aloeL.jpg, aloeR.jpg, aloeGT.png");
      sub.add_option("--step", o->step_px, "truth sampled every N pixels (default 2)")
          ->check(integer_in(1, 16));
      sub.add_option("--json", o->json_out, "write the results as JSON to a file, or - for stdout");
      return [o] { return run(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
