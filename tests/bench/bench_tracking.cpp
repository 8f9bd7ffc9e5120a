// Tag detection speed on synthetic frames with one tag: Nadir's defaults and
// an ROI around the tag, against the AprilTag library's defaults, same frames,
// same run. The fps counters give the ratios (see the tracking report).
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "engine/tracking/tag_detector.h"
#include "tests/tracking/synthetic_tag_frame.h"

namespace nadir {
namespace {

struct Frame {
  cv::Mat grey;
  cv::Rect roi;  // around the tag, as temporal tracking would predict it
};

const Frame& frame_for(int width, int height) {
  static std::map<int, Frame> frames;
  auto it = frames.find(width);
  if (it != frames.end()) return it->second;
  // A 0.305 m tag a few metres below: ~60 px across at any resolution here,
  // off centre and rotated.
  const double edge_px = 60.0 * width / 1280.0 + 20.0;
  const cv::Point2d centre(width * 0.62, height * 0.41);
  const TagCorners c = testing::square_tag_corners(centre, edge_px, 23.0);
  Frame f;
  f.grey = testing::tag_frame({width, height}, "tag36h11", 4, c, {}, 99);
  const int half = static_cast<int>(edge_px * 1.5);
  f.roi = cv::Rect(int(centre.x) - half, int(centre.y) - half, 2 * half, 2 * half);
  return frames.emplace(width, f).first->second;
}

void run(benchmark::State& state, const TagDetectorParams& params, bool use_roi) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const Frame& f = frame_for(w, h);
  auto detector = TagDetector::create(params);
  if (!detector) {
    state.SkipWithError(detector.error().message.c_str());
    return;
  }
  int found = 0;
  for (auto _ : state) {
    auto result = use_roi ? detector->detect(f.grey, f.roi) : detector->detect(f.grey);
    found = result.ok() ? static_cast<int>(result->size()) : -1;
    benchmark::DoNotOptimize(found);
  }
  if (found != 1) state.SkipWithError("tag not found");
  state.counters["found"] = found;
  state.counters["fps"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_LibraryDefaults(benchmark::State& s) {
  run(s, TagDetectorParams::library_defaults("tag36h11"), false);
}
void BM_NadirDefaults(benchmark::State& s) { run(s, TagDetectorParams{}, false); }
void BM_NadirRoi(benchmark::State& s) {
  // In the ROI the tag is decoded at full resolution (no decimation needed).
  TagDetectorParams p;
  p.quad_decimate = 1.0f;
  p.threads = 1;
  run(s, p, true);
}
void BM_NadirRoiDecimated(benchmark::State& s) { run(s, TagDetectorParams{}, true); }

#define NADIR_SIZES                   \
  ->Args({640, 480})                  \
      ->Args({1280, 720})             \
      ->Args({1920, 1080})            \
      ->Unit(benchmark::kMillisecond) \
      ->UseRealTime()
BENCHMARK(BM_LibraryDefaults) NADIR_SIZES;
BENCHMARK(BM_NadirDefaults) NADIR_SIZES;
BENCHMARK(BM_NadirRoi) NADIR_SIZES;
BENCHMARK(BM_NadirRoiDecimated) NADIR_SIZES;

}  // namespace
}  // namespace nadir

BENCHMARK_MAIN();
