// nadir-cli experiment-tracking-offsets / experiment-tracking-range: the
// thesis' Tables 4.2 and 4.3 reproduced in the synthetic nadir view.
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "engine/experiments/camera_sizing.h"
#include "engine/experiments/offset_experiment.h"
#include "engine/experiments/range_experiment.h"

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
  bool static_only = false, vibration_only = false;
  int only_width = 0;
  double only_hfov_deg = 0;
  int jobs = 2;  // cells run side by side
};

int run_range(const RangeOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  std::printf(
      "Table 4.3 in the simulator: the farthest range at which the %.3f m %s tag is found in >= %d "
      "of %d frames (more than 3 per second at %.0f fps), static (S) and with vibration blur (V: "
      "%.2f deg at %.0f Hz, %.0f ms exposure), beside the thesis' ARToolKit figures.\n"
      "  decoded: fresh detections, no decimation, no history\n"
      "  tracked: the RobotTracker, which has the robot from when it hangs close below the camera "
      "(tag %.0f px across) and keeps it as it descends and drives off (%.0f %% farther per "
      "frame)\n",
      opt.exp.tag_size_m, opt.exp.family.c_str(), opt.exp.min_found_per_window,
      opt.exp.frames_per_window, opt.exp.camera_fps, opt.exp.vibration_amplitude_deg,
      opt.exp.vibration_frequency_hz, opt.exp.exposure_ms, opt.exp.start_edge_px,
      100 * opt.exp.tracked_step);
  std::printf("%-10s %5s %4s | %9s %6s | %9s %6s | %9s | %7s %7s | %8s\n", "resolution", "hfov",
              "vib", "decoded_m", "px", "tracked_m", "px", "thesis_m", "dec/th", "trk/th",
              "trk_ms");
  struct Job {
    ThesisSizingCell cell;
    bool vibration;
  };
  std::vector<Job> jobs;
  for (const ThesisSizingCell& c : thesis_table_4_3()) {
    if (opt.only_width && c.width_px != opt.only_width) continue;
    if (opt.only_hfov_deg > 0 && std::abs(c.hfov_deg - opt.only_hfov_deg) > 0.05) continue;
    for (int vib = opt.vibration_only ? 1 : 0; vib < (opt.static_only ? 1 : 2); ++vib)
      jobs.push_back({c, vib == 1});
  }
  // Cells are independent and seeded: run them side by side, print in order.
  std::vector<std::optional<Expected<RangeCellResult>>> results(jobs.size());
  std::mutex mutex;
  std::condition_variable done;
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (int w = 0; w < std::max(1, opt.jobs); ++w)
    workers.emplace_back([&] {
      for (std::size_t i; (i = next++) < jobs.size();) {
        auto r = run_range_cell(jobs[i].cell.width_px, jobs[i].cell.height_px,
                                jobs[i].cell.hfov_deg, jobs[i].vibration, opt.exp);
        std::lock_guard lock(mutex);
        results[i].emplace(std::move(r));
        done.notify_all();
      }
    });
  int short_cells = 0, decoded_short = 0, status = kExitOk;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    std::unique_lock lock(mutex);
    done.wait(lock, [&] { return results[i].has_value(); });
    const Expected<RangeCellResult>& r = *results[i];
    if (!r) {
      status = fail_bad_input(r.error().message);
      next = jobs.size();  // no new cells
      break;
    }
    const ThesisSizingCell& c = jobs[i].cell;
    const bool vib = jobs[i].vibration;
    const double thesis = vib ? c.vibration_range_m : c.static_range_m;
    const std::string res = std::to_string(c.width_px) + "x" + std::to_string(c.height_px);
    if (r->tracked_range_m < thesis) ++short_cells;
    if (r->decoded_range_m < thesis) ++decoded_short;
    std::printf("%-10s %5.1f %4s | %9.1f %6.1f | %9.1f %6.1f | %9.0f | %7.2f %7.2f | %8.2f\n",
                res.c_str(), c.hfov_deg, vib ? "V" : "S", r->decoded_range_m, r->decoded_edge_px,
                r->tracked_range_m, r->tracked_edge_px, thesis, r->decoded_range_m / thesis,
                r->tracked_range_m / thesis, r->tracker_mean_latency_ms);
    std::fflush(stdout);
  }
  for (std::thread& t : workers) t.join();
  if (status != kExitOk) return status;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "short of the thesis: tracked range in %d of %zu cells, decoded range in %d (a tag36h11 "
      "needs ~10 px to decode; ARToolKit's marker was found at ~8.7 px); %.1f s\n",
      short_cells, jobs.size(), decoded_short, s);
  return kExitOk;
}

const RegisterCommand kRegisterOffsets{
    "experiment-tracking-offsets",
    "Thesis Table 4.2: x/y offsets of a tag on a grid by the area and pose methods",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<OffsetExperimentOptions>();
      sub.add_option("--width", o->width_px, "Image width, px")
          ->capture_default_str()
          ->check(integer_in(64, 4096));
      sub.add_option("--height", o->height_px, "Image height, px")
          ->capture_default_str()
          ->check(integer_in(64, 4096));
      sub.add_option("--hfov-deg", o->hfov_deg, "Horizontal field of view")
          ->capture_default_str()
          ->check(finite_in(1, 170));
      sub.add_option("--family", o->family, "Tag family")->capture_default_str();
      sub.add_option("--tilt-x-deg", o->tilt_x_deg, "Camera tilt about its x axis")
          ->capture_default_str()
          ->check(finite_in(-45, 45));
      sub.add_option("--tilt-y-deg", o->tilt_y_deg, "Camera tilt about its y axis")
          ->capture_default_str()
          ->check(finite_in(-45, 45));
      return [o] { return run_offsets(*o); };
    }};

const RegisterCommand kRegisterRange{
    "experiment-tracking-range",
    "Thesis Table 4.3: decoded and tracked range of the 0.305 m tag by resolution and hfov",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<RangeOptions>();
      sub.add_option("--family", o->exp.family, "Tag family")->capture_default_str();
      sub.add_option("--tag-size-m", o->exp.tag_size_m, "Detection edge, m")
          ->capture_default_str()
          ->check(positive_up_to(10));
      sub.add_option("--width", o->only_width, "Only this resolution (image width, px)")
          ->check(integer_in(1, 4096));
      sub.add_option("--hfov-deg", o->only_hfov_deg, "Only this field of view (61.7, 45, 30)")
          ->check(finite_in(1, 170));
      sub.add_flag("--static-only", o->static_only, "Skip the vibration runs");
      sub.add_flag("--vibration-only", o->vibration_only, "Skip the static runs");
      sub.add_option("--start-edge-px", o->exp.start_edge_px,
                     "Tag edge when the tracker first sees it (lowering starts)")
          ->capture_default_str()
          ->check(finite_in(10, 1000));
      sub.add_option("--exposure-ms", o->exp.exposure_ms, "Exposure under vibration")
          ->capture_default_str()
          ->check(finite_in(0, 200));
      sub.add_option("--jobs", o->jobs, "Cells computed side by side")
          ->capture_default_str()
          ->check(integer_in(1, 16));
      sub.add_option("--tracked-step", o->exp.tracked_step, "Distance growth per frame")
          ->capture_default_str()
          ->check(finite_in(0.001, 0.5));
      sub.add_option("--vibration-deg", o->exp.vibration_amplitude_deg, "Vibration amplitude")
          ->capture_default_str()
          ->check(finite_in(0, 10));
      return [o] { return run_range(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
