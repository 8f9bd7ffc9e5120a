// nadir-cli experiment-tracking-offsets / experiment-tracking-range: the
// thesis' Tables 4.2 and 4.3 reproduced in the synthetic nadir view.
#include <chrono>
#include <cstdio>

#include "app/cli/command_registry.h"
#include "engine/tracking/camera_sizing.h"
#include "engine/tracking/offset_experiment.h"
#include "engine/tracking/range_experiment.h"

namespace nadir::cli {
namespace {

int run_offsets(const OffsetExperimentOptions& o) {
  auto rows = run_offset_experiment(o);
  if (!rows) return fail_bad_input(rows.error().message);
  std::printf(
      "Table 4.2: %s tag %.4f m, %dx%d, hfov %.1f deg, %.2f m from the grid (tilt %.1f/%.1f deg)\n"
      "errors in %% of the view's width (x) / height (y) in the grid plane\n",
      o.family.c_str(), o.tag_size_m, o.width_px, o.height_px, o.hfov_deg, o.distance_m,
      o.tilt_x_deg, o.tilt_y_deg);
  std::printf("%-8s %7s %7s | %7s %7s %6s %6s | %7s %7s %6s %6s | %6s %6s\n", "pos", "true_x",
              "true_y", "area_x", "area_y", "err_x%", "err_y%", "pose_x", "pose_y", "err_x%",
              "err_y%", "th_x%", "th_y%");
  double worst = 0;
  int missed = 0;
  for (const OffsetExperimentRow& r : *rows) {
    const std::string pos = "(" + std::to_string(r.grid_x) + "," + std::to_string(r.grid_y) + ")";
    if (!r.detected) {
      ++missed;
      std::printf("%-8s %7.3f %7.3f | not detected\n", pos.c_str(), r.truth_x_m, r.truth_y_m);
      continue;
    }
    worst = std::max(
        {worst, r.area_error_x_pct, r.area_error_y_pct, r.pose_error_x_pct, r.pose_error_y_pct});
    std::printf(
        "%-8s %7.3f %7.3f | %7.3f %7.3f %6.2f %6.2f | %7.3f %7.3f %6.2f %6.2f | %6.1f %6.1f\n",
        pos.c_str(), r.truth_x_m, r.truth_y_m, r.area_x_m, r.area_y_m, r.area_error_x_pct,
        r.area_error_y_pct, r.pose_x_m, r.pose_y_m, r.pose_error_x_pct, r.pose_error_y_pct,
        r.thesis_error_x_pct, r.thesis_error_y_pct);
  }
  std::printf("worst error %.2f %% (thesis: 1.8 %%), %d of %zu positions not detected\n", worst,
              missed, rows->size());
  return kExitOk;
}

struct RangeOptions {
  RangeExperimentOptions exp;
  bool static_only = false;
  int only_width = 0;
};

int run_range(const RangeOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  std::printf(
      "Table 4.3: %s tag %.3f m, found in >= %d of %d frames per window (%.0f fps); decoded = "
      "fresh detection (no decimation), tracked = RobotTracker acquired at %.0f px, then moving "
      "away %.0f %% per frame; vibration %.2f deg at %.0f Hz, %.0f ms exposure\n",
      opt.exp.family.c_str(), opt.exp.tag_size_m, opt.exp.min_found_per_window,
      opt.exp.frames_per_window, opt.exp.camera_fps, opt.exp.start_edge_px,
      100 * opt.exp.tracked_step, opt.exp.vibration_amplitude_deg, opt.exp.vibration_frequency_hz,
      opt.exp.exposure_ms);
  std::printf("%-10s %5s %4s | %9s %6s | %9s %6s | %9s | %7s %7s | %8s\n", "resolution", "hfov",
              "vib", "decoded_m", "px", "tracked_m", "px", "thesis_m", "dec/th", "trk/th",
              "trk_ms");
  int short_cells = 0, cells = 0;
  for (const ThesisSizingCell& c : thesis_table_4_3()) {
    if (opt.only_width && c.width_px != opt.only_width) continue;
    for (int vib = 0; vib < (opt.static_only ? 1 : 2); ++vib) {
      auto r = run_range_cell(c.width_px, c.height_px, c.hfov_deg, vib == 1, opt.exp);
      if (!r) return fail_bad_input(r.error().message);
      const double thesis = vib ? c.vibration_range_m : c.static_range_m;
      const std::string res = std::to_string(c.width_px) + "x" + std::to_string(c.height_px);
      ++cells;
      if (r->tracked_range_m < thesis) ++short_cells;
      std::printf("%-10s %5.1f %4s | %9.1f %6.1f | %9.1f %6.1f | %9.0f | %7.2f %7.2f | %8.2f\n",
                  res.c_str(), c.hfov_deg, vib ? "V" : "S", r->decoded_range_m, r->decoded_edge_px,
                  r->tracked_range_m, r->tracked_edge_px, thesis, r->decoded_range_m / thesis,
                  r->tracked_range_m / thesis, r->tracker_mean_latency_ms);
      std::fflush(stdout);
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("tracked range short of the thesis in %d of %d cells; %.1f s\n", short_cells, cells,
              s);
  return kExitOk;
}

const RegisterCommand kRegisterOffsets{
    "experiment-tracking-offsets",
    "Thesis Table 4.2: x/y offsets of a tag on a grid by the area and pose methods",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<OffsetExperimentOptions>();
      sub.add_option("--width", o->width_px, "Image width, px")->capture_default_str();
      sub.add_option("--height", o->height_px, "Image height, px")->capture_default_str();
      sub.add_option("--hfov-deg", o->hfov_deg, "Horizontal field of view")->capture_default_str();
      sub.add_option("--family", o->family, "Tag family")->capture_default_str();
      sub.add_option("--tilt-x-deg", o->tilt_x_deg, "Camera tilt about its x axis")
          ->capture_default_str();
      sub.add_option("--tilt-y-deg", o->tilt_y_deg, "Camera tilt about its y axis")
          ->capture_default_str();
      return [o] { return run_offsets(*o); };
    }};

const RegisterCommand kRegisterRange{
    "experiment-tracking-range",
    "Thesis Table 4.3: decoded and tracked range of the 0.305 m tag by resolution and hfov",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<RangeOptions>();
      sub.add_option("--family", o->exp.family, "Tag family")->capture_default_str();
      sub.add_option("--tag-size-m", o->exp.tag_size_m, "Detection edge, m")->capture_default_str();
      sub.add_option("--width", o->only_width, "Only this resolution (image width, px)");
      sub.add_flag("--static-only", o->static_only, "Skip the vibration runs");
      sub.add_option("--tracked-step", o->exp.tracked_step, "Distance growth per frame")
          ->capture_default_str();
      sub.add_option("--vibration-deg", o->exp.vibration_amplitude_deg, "Vibration amplitude")
          ->capture_default_str();
      return [o] { return run_range(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
