// Seeking in the replay of a 30-minute mission: the model at a random time,
// rebuilt from the nearest snapshot, against rebuilding it from the first
// event (the baseline, same events, same process). The mission is
// synthesised: telemetry and track samples at 10 Hz, a frame every 0.5 s, an
// alarm and its acknowledgement every 10 s.
#include <benchmark/benchmark.h>

#include <random>

#include "replay/replay_timeline.h"

namespace {

using namespace nadir;

RecordedMission thirty_minute_mission() {
  RecordedMission m;
  const auto add = [&](double t, MissionState s, EventPayload what, std::string text = "") {
    MissionEvent e;
    e.t_s = t;
    e.state = s;
    e.text = std::move(text);
    e.what = std::move(what);
    m.events.push_back(std::move(e));
  };
  add(0, MissionState::Idle, ev::MissionOpened{"operator", {}, 45}, "opened");
  add(0, MissionState::Track, ev::StateChanged{MissionState::Lower, MissionState::Track}, "track");
  const auto jpeg = std::make_shared<const std::vector<std::uint8_t>>(30000, 0x55);
  int alarm = 1;
  for (int tick = 1; tick <= 18000; ++tick) {
    const double t = tick * 0.1;
    ev::Telemetry telemetry;
    telemetry.vehicle.pose.tether_m = 2.3;
    telemetry.vehicle.pose.east_m = 0.001 * tick;
    add(t, MissionState::Track, telemetry);
    TrackSampleRecord s;
    s.t_s = t;
    s.detected = true;
    s.range_m = 2.2;
    add(t, MissionState::Track, ev::TrackSample{s, {}});
    if (tick % 5 == 0) add(t, MissionState::Track, ev::NadirFrame{jpeg, {}});
    if (tick % 100 == 0) {
      add(t, MissionState::Track,
          ev::AlarmRaised{alarm, "unsafe-move:1", AlarmSeverity::Warning, false, false, 1},
          "entering unacceptable terrain ahead");
      add(t + 0.05, MissionState::Track, ev::AlarmAcknowledged{alarm++, "operator"}, "ack");
    }
  }
  return m;
}

void seek(benchmark::State& state, std::size_t snapshot_every) {
  const ReplayTimeline timeline(thirty_minute_mission(), snapshot_every);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> at(0, timeline.duration_s());
  for (auto _ : state) benchmark::DoNotOptimize(timeline.model_at(at(rng)));
  state.counters["events"] = double(timeline.mission().events.size());
}

// The console's timeline: snapshots every 2048 events.
void BM_SeekWithSnapshots(benchmark::State& state) { seek(state, 2048); }
// Baseline: every seek applies the events from the first one.
void BM_SeekFromTheStart(benchmark::State& state) { seek(state, SIZE_MAX); }

BENCHMARK(BM_SeekWithSnapshots)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SeekFromTheStart)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
