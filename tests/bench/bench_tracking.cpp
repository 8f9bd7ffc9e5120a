// Tag detection speed on the same synthetic frames (one moving, turning tag
// on a textured ground) at 640x480, 1280x720 and 1920x1080: the AprilTag
// library's defaults, Nadir's detector defaults over the whole frame, and
// the RobotTracker (region of interest around the predicted position) --
// all in one run, with the ratios printed at the end. CPU times are the
// whole process's (every detector thread), not only the main thread's.
// Also: the first full-frame acquisition of a fresh tracker, and frame ->
// centering command latency (track, pose, level offset, command) per frame,
// each against the library's defaults on every full frame.
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "engine/camera/camera_intrinsics.h"
#include "engine/common/stopwatch.h"
#include "engine/tracking/centering.h"
#include "engine/tracking/geo_rectify.h"
#include "engine/tracking/robot_tracker.h"
#include "engine/tracking/tag_detector.h"
#include "engine/tracking/tag_pose.h"
#include "tests/tracking/synthetic_tag_frame.h"

namespace nadir {
namespace {

constexpr int kTagId = 4;
constexpr int kFrames = 30;  // played forwards then backwards: continuous motion
constexpr double kFps = 30.0;

struct Sequence {
  std::vector<cv::Mat> grey;
  std::vector<cv::Point2d> centre;
};

// The robot's 0.305 m tag a few metres below: 60 px at 1280 px wide (plus
// 20), crossing a fifth of the frame and turning 30 deg over the sequence.
const Sequence& sequence_for(int width, int height) {
  static std::map<int, Sequence> cache;
  auto it = cache.find(width);
  if (it != cache.end()) return it->second;
  Sequence s;
  const double edge_px = 60.0 * width / 1280.0 + 20.0;
  for (int k = 0; k < kFrames; ++k) {
    const double u = double(k) / (kFrames - 1);
    const cv::Point2d centre(width * (0.45 + 0.2 * u), height * (0.40 + 0.1 * std::sin(3 * u)));
    const TagCorners c = testing::square_tag_corners(centre, edge_px, 23.0 + 30.0 * u);
    s.grey.push_back(testing::tag_frame({width, height}, "tag36h11", kTagId, c, {}, 99 + k));
    s.centre.push_back(centre);
  }
  return cache.emplace(width, std::move(s)).first->second;
}

int frame_at(std::int64_t i) {  // 0, 1, ..., 29, 28, ..., 1, 0, 1, ...
  const int period = 2 * (kFrames - 1);
  const int k = int(i % period);
  return k < kFrames ? k : period - k;
}

void set_counters(benchmark::State& state, int found, std::int64_t frames) {
  state.counters["found_pct"] = frames ? 100.0 * found / double(frames) : 0.0;
  state.counters["fps"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  if (found < frames) state.SkipWithError("the tag was missed in some frames");
}

void detect_full_frames(benchmark::State& state, const TagDetectorParams& params) {
  const Sequence& s = sequence_for(int(state.range(0)), int(state.range(1)));
  auto detector = TagDetector::create(params);
  if (!detector) {
    state.SkipWithError(detector.error().message.c_str());
    return;
  }
  std::int64_t i = 0;
  int found = 0;
  for (auto _ : state) {
    auto result = detector->detect(s.grey[frame_at(i++)]);
    if (result.ok())
      for (const TagDetection& d : *result) found += d.id == kTagId;
    benchmark::DoNotOptimize(result);
  }
  set_counters(state, found, i);
}

// The baseline: apriltag_detector_create()'s settings (decimation 2,
// refine_edges, one thread), every id of the family.
void BM_LibraryDefaults(benchmark::State& s) {
  detect_full_frames(s, TagDetectorParams::library_defaults("tag36h11"));
}

// Nadir's detector defaults on the whole frame (a full-frame search, as
// after a loss): the robot's id, two threads.
void BM_NadirDefaults(benchmark::State& s) {
  TagDetectorParams p;
  p.tag_id = kTagId;
  detect_full_frames(s, p);
}

// Tracking: the RobotTracker over the moving sequence; after the first
// frame it searches a region of interest around the predicted position.
void BM_NadirTracking(benchmark::State& state) {
  const Sequence& s = sequence_for(int(state.range(0)), int(state.range(1)));
  RobotTrackerParams p;
  p.detector.tag_id = kTagId;
  auto tracker = RobotTracker::create(p);
  if (!tracker) {
    state.SkipWithError(tracker.error().message.c_str());
    return;
  }
  std::int64_t i = 0;
  int found = 0, full_frame = 0;
  for (auto _ : state) {
    const int k = frame_at(i);
    auto r = tracker->track(s.grey[k], double(i++) / kFps);
    if (r.ok() && r->state == TrackState::kDecoded &&
        std::hypot(r->center_px.x - s.centre[k].x, r->center_px.y - s.centre[k].y) < 2)
      ++found;
    if (r.ok()) full_frame += r->full_frame;
    benchmark::DoNotOptimize(r);
  }
  set_counters(state, found, i);
  state.counters["full_frame"] = full_frame;  // searches of the whole frame (the first one)
}

double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5));
  return v[k];
}

// Figures for the summary, by benchmark name and size.
std::map<std::string, std::map<std::string, double>>& extra() {
  static std::map<std::string, std::map<std::string, double>> m;
  return m;
}

std::string size_key(benchmark::State& state) {
  return std::to_string(state.range(0)) + "/" + std::to_string(state.range(1));
}

// The first frame of a fresh tracker: a full-frame search (acquisition).
// Each iteration builds a tracker (not timed) and times its first frame.
void BM_Acquisition(benchmark::State& state) {
  const Sequence& s = sequence_for(int(state.range(0)), int(state.range(1)));
  RobotTrackerParams p;
  p.detector.tag_id = kTagId;
  std::vector<double> wall, cpu;
  int found = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto tracker = RobotTracker::create(p);
    state.ResumeTiming();
    const Stopwatch watch;
    const double c0 = process_cpu_ms();
    auto r = tracker->track(s.grey[0], 0.0);
    cpu.push_back(process_cpu_ms() - c0);
    wall.push_back(watch.elapsed_ms());
    found += r.ok() && r->state == TrackState::kDecoded;
  }
  auto& e = extra()["acquisition/" + size_key(state)];
  e["wall_ms"] = percentile(wall, 0.5);
  e["cpu_ms"] = percentile(cpu, 0.5);
  state.counters["median_wall_ms"] = e["wall_ms"];
  state.counters["median_cpu_ms"] = e["cpu_ms"];
  if (found < int(wall.size())) state.SkipWithError("the tag was not acquired");
}

// Frame -> centering command, as the mission's tracking step runs it: the
// tag found in the frame, its pose from the camera model, the level offset
// and the centering command. `tracker` false: the library's defaults on
// every full frame (the baseline). Latency per frame includes the
// acquisition frame; a fresh tracker for each sequence.
void frame_to_command(benchmark::State& state, bool tracker_path) {
  const int w = int(state.range(0)), h = int(state.range(1));
  const Sequence& s = sequence_for(w, h);
  auto intrinsics = CameraIntrinsics::from_hfov(w, h, 60.0);
  if (!intrinsics) {
    state.SkipWithError(intrinsics.error().message.c_str());
    return;
  }
  // 300 frames through the tracker; the full-frame baseline is slow enough
  // that 60 give its percentiles.
  const int sequence = tracker_path ? 300 : 60;
  std::vector<double> latency, cpu;  // wall and all threads' CPU, ms a frame
  int commands = 0;
  std::int64_t frames = 0;
  for (auto _ : state) {
    state.PauseTiming();
    RobotTrackerParams p;
    p.detector.tag_id = kTagId;
    auto tracker = RobotTracker::create(p);
    auto library = TagDetector::create(TagDetectorParams::library_defaults("tag36h11"));
    CenteringController centering;
    state.ResumeTiming();
    for (int i = 0; i < sequence; ++i, ++frames) {
      const cv::Mat& frame = s.grey[frame_at(i)];
      const double t = double(i) / kFps;
      const Stopwatch watch;
      const double c0 = process_cpu_ms();
      TagCorners corners{};
      bool seen = false;
      if (tracker_path) {
        auto r = tracker->track(frame, t);
        seen = r.ok() && r->seen();
        if (seen) corners = r->corners_px;
      } else if (auto tags = library->detect(frame); tags.ok()) {
        for (const TagDetection& d : *tags)
          if (d.id == kTagId) {
            corners = d.corners_px;
            seen = true;
            break;
          }
      }
      CenteringCommand cmd;
      if (seen)
        if (auto pose = estimate_tag_pose(corners, *intrinsics, 0.305)) {
          const LevelOffset level = rectify_to_level(pose->position_m, VehicleAttitude{});
          cmd = centering.update(level.north_m, level.east_m, t);
          ++commands;
        }
      benchmark::DoNotOptimize(cmd);
      latency.push_back(watch.elapsed_ms());
      cpu.push_back(process_cpu_ms() - c0);
    }
  }
  auto& e =
      extra()[std::string(tracker_path ? "command" : "command_library") + "/" + size_key(state)];
  e["p50_ms"] = percentile(latency, 0.5);
  e["p99_ms"] = percentile(latency, 0.99);
  e["max_ms"] = percentile(latency, 1.0);
  e["p99_cpu_ms"] = percentile(cpu, 0.99);  // what the frame costs, whatever else runs
  state.counters["p50_ms"] = e["p50_ms"];
  state.counters["p99_ms"] = e["p99_ms"];
  state.counters["max_ms"] = e["max_ms"];
  state.counters["commands_pct"] = frames ? 100.0 * commands / double(frames) : 0.0;
}

void BM_FrameToCommand(benchmark::State& s) { frame_to_command(s, true); }
void BM_FrameToCommandLibrary(benchmark::State& s) { frame_to_command(s, false); }

#define NADIR_SIZES                   \
  ->Args({640, 480})                  \
      ->Args({1280, 720})             \
      ->Args({1920, 1080})            \
      ->Unit(benchmark::kMillisecond) \
      ->UseRealTime()                 \
      ->MeasureProcessCPUTime()       \
      ->MinTime(1.0)
BENCHMARK(BM_LibraryDefaults) NADIR_SIZES;
BENCHMARK(BM_NadirDefaults) NADIR_SIZES;
BENCHMARK(BM_NadirTracking) NADIR_SIZES;
BENCHMARK(BM_Acquisition)
    ->Args({1280, 720})
    ->Args({1920, 1080})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(15);
BENCHMARK(BM_FrameToCommand)
    ->Args({1280, 720})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(3);
BENCHMARK(BM_FrameToCommandLibrary)
    ->Args({1280, 720})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(1);

// Frames per second of each benchmark and size, then the ratios against the
// library's defaults measured in this run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred || run.iterations == 0) continue;
      const std::string name = run.benchmark_name();  // "BM_X/1280/720/min_time:1.000/real_time"
      const auto slash = name.find('/');
      const std::string bench = name.substr(0, slash);
      const std::string size =
          name.substr(slash + 1, name.find('/', name.find('/', slash + 1) + 1) - slash - 1);
      const double seconds_per_frame =
          run.real_accumulated_time / double(run.iterations);  // seconds
      fps_[size][bench] = 1.0 / seconds_per_frame;
      cpu_ms_[size][bench] = 1e3 * run.cpu_accumulated_time / double(run.iterations);
      if (std::find(sizes_.begin(), sizes_.end(), size) == sizes_.end()) sizes_.push_back(size);
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nframes per second (same frames, same run) and ratios to the library defaults\n");
    std::printf("%-10s %10s %10s %10s %14s %14s\n", "size", "library", "nadir", "tracking",
                "nadir/library", "track/library");
    for (const std::string& size : sizes_) {
      auto& f = fps_[size];
      const double lib = f["BM_LibraryDefaults"], nad = f["BM_NadirDefaults"],
                   trk = f["BM_NadirTracking"];
      std::printf("%-10s %10.1f %10.1f %10.1f %14.2f %14.2f\n", size.c_str(), lib, nad, trk,
                  lib > 0 ? nad / lib : 0.0, lib > 0 ? trk / lib : 0.0);
    }
    std::printf("\nCPU ms per frame, all threads of the process\n");
    std::printf("%-10s %10s %10s %10s\n", "size", "library", "nadir", "tracking");
    for (const std::string& size : sizes_) {
      auto& c = cpu_ms_[size];
      std::printf("%-10s %10.2f %10.2f %10.2f\n", size.c_str(), c["BM_LibraryDefaults"],
                  c["BM_NadirDefaults"], c["BM_NadirTracking"]);
    }
    std::printf("targets: tracking >= 60 fps at 1280x720 and >= 2x the library defaults\n");
    for (auto& [name, e] : extra()) {
      if (name.rfind("acquisition/", 0) == 0)
        std::printf("first full-frame acquisition %s: median %.1f ms wall, %.1f ms CPU\n",
                    name.substr(12).c_str(), e["wall_ms"], e["cpu_ms"]);
      else
        std::printf(
            "frame -> command %s: p50 %.2f ms, p99 %.2f ms, max %.2f ms (wall); p99 %.2f ms CPU\n",
            name.c_str(), e["p50_ms"], e["p99_ms"], e["max_ms"], e["p99_cpu_ms"]);
    }
    std::printf("targets: acquisition <= 20 ms at 1280x720, frame -> command p99 <= 10 ms\n");
  }

 private:
  std::vector<std::string> sizes_;
  std::map<std::string, std::map<std::string, double>> fps_, cpu_ms_;
};

}  // namespace
}  // namespace nadir

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  nadir::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
