// nadir-cli experiment-alarms: how many alarms the operator gets while
// tracking, in the headless default mission with the scripted operator, over
// a range of seeds, against the unsafe-move hysteresis (the time the robot
// must spend on safe ground before a new unsafe-move alarm may be raised).
// Each seed's mission runs once, with the configured hysteresis; the other
// values are evaluated on the same missions by running the episode monitor
// (mission/alarm_episodes.h) over the model after each track sample, as the
// mission does: alarms do not steer the robot or the UAV, so the missions
// would be the same. The run checks that the configured value's offline
// count equals the live one.
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/analysis_io.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "mission/alarm_keys.h"
#include "mission/auto_operator.h"
#include "mission/memory_store.h"
#include "mission/sim/sim_devices.h"
#include "mission/sim/sim_mission_info.h"

namespace nadir::cli {
namespace {

struct AlarmExperimentOptions {
  std::string scene = "mission_default";
  std::uint64_t first_seed = 1, last_seed = 20;
  std::vector<double> clear_s = {0, 0.5, 1, 2, 3, 5, 8, 12};
  std::string json_out;
};

struct SeedResult {
  std::uint64_t seed = 0;
  std::string outcome;
  int live_unsafe = 0;      // unsafe-move annunciations while tracking, live
  int live_other = 0;       // every other alarm annunciation while tracking
  int live_new_alarms = 0;  // distinct alarms raised while tracking
  std::vector<int> unsafe;  // per hysteresis value, offline
  double track_s = 0;
};

Expected<SeedResult> run_seed(const AlarmExperimentOptions& o, std::uint64_t seed) {
  auto sim = SimDevices::create({o.scene, seed, false});
  if (!sim) return sim.error();
  MemoryMissionStore store;
  ManualClock clock;
  MissionConfig config;
  config.control_period_s = 0.5;  // as nadir-cli mission --sim --auto
  Mission mission((*sim)->devices(), store, clock, config, /*synchronous_work=*/true);
  SeedResult r;
  r.seed = seed;
  std::vector<UnsafeMoveEpisodes> monitors;
  for (double h : o.clear_s) monitors.emplace_back(h);
  r.unsafe.assign(o.clear_s.size(), 0);
  double track_start_s = -1;
  mission.set_event_observer([&](const MissionEvent& e, const MissionModel& m) {
    if (e.state != MissionState::Track) return;
    if (track_start_s < 0) track_start_s = e.t_s;
    r.track_s = e.t_s - track_start_s;
    if (const auto* raised = std::get_if<ev::AlarmRaised>(&e.what)) {
      (raised->key == alarm_key::kUnsafeMove ? r.live_unsafe : r.live_other) += 1;
      r.live_new_alarms += raised->repeat ? 0 : 1;
    } else if (std::holds_alternative<ev::TrackSample>(e.what)) {
      for (std::size_t i = 0; i < monitors.size(); ++i)
        r.unsafe[i] += monitors[i].observe(m).kind == EpisodeStep::Kind::Raise;
    }
  });
  if (Status s = mission.open(sim_mission_info("experiment", o.scene, seed, config, **sim)); !s)
    return s.error();
  SimDevices* devices = sim->get();
  AutoOperator op(mission, [devices](double f, double t) { devices->drive_robot(f, t); });
  while (!is_terminal(mission.model().state) && mission.model().t_s < 900) {
    op.act();
    clock.advance(0.1);
    mission.update();
  }
  r.outcome = mission.model().outcome;
  return r;
}

void print_table(const AlarmExperimentOptions& o, const std::vector<SeedResult>& results) {
  std::printf(
      "seed  outcome     track_s  live: unsafe other new |  unsafe-move alarms at "
      "hysteresis (s):");
  for (double h : o.clear_s) std::printf(" %5.1f", h);
  std::printf("\n");
  for (const SeedResult& r : results) {
    std::printf("%4llu  %-10s  %7.1f        %5d %5d %3d |                                 ",
                (unsigned long long)r.seed, r.outcome.c_str(), r.track_s, r.live_unsafe,
                r.live_other, r.live_new_alarms);
    for (int n : r.unsafe) std::printf(" %5d", n);
    std::printf("\n");
  }
}

nlohmann::json summarise(const AlarmExperimentOptions& o, const std::vector<SeedResult>& results) {
  nlohmann::json curve = nlohmann::json::array();
  std::printf(
      "\nalarms raised during tracking (unsafe-move + others), per mission that tracked:\n");
  std::printf("hysteresis_s  mean   max  missions<=3\n");
  for (std::size_t i = 0; i < o.clear_s.size(); ++i) {
    int n = 0, worst = 0, within = 0;
    double sum = 0;
    for (const SeedResult& r : results) {
      if (r.track_s <= 0) continue;
      const int total = r.unsafe[i] + r.live_other;
      ++n;
      sum += total;
      worst = std::max(worst, total);
      within += total <= 3;
    }
    const double mean = n ? sum / n : 0;
    std::printf("%12.1f  %5.2f  %4d  %3d/%d\n", o.clear_s[i], mean, worst, within, n);
    curve.push_back({{"hysteresis_s", o.clear_s[i]},
                     {"missions", n},
                     {"mean_alarms", mean},
                     {"max_alarms", worst},
                     {"missions_within_3", within}});
  }
  nlohmann::json seeds = nlohmann::json::array();
  for (const SeedResult& r : results)
    seeds.push_back({{"seed", r.seed},
                     {"outcome", r.outcome},
                     {"track_s", r.track_s},
                     {"live_unsafe", r.live_unsafe},
                     {"live_other", r.live_other},
                     {"live_new_alarms", r.live_new_alarms},
                     {"unsafe_by_hysteresis", r.unsafe}});
  return {{"scene", o.scene},
          {"configured_hysteresis_s", MissionConfig{}.unsafe_move_clear_s},
          {"curve", curve},
          {"seeds", seeds}};
}

int run_alarm_experiment(const AlarmExperimentOptions& o) {
  if (o.first_seed > o.last_seed)
    return fail_bad_input("experiment-alarms: --first-seed is after --last-seed");
  if (Status s = check_output_paths({o.json_out}); !s) return fail_bad_input(s.error().message);
  std::vector<SeedResult> results;
  const double configured = MissionConfig{}.unsafe_move_clear_s;
  bool consistent = true;
  for (std::uint64_t seed = o.first_seed; seed <= o.last_seed; ++seed) {
    auto r = run_seed(o, seed);
    if (!r) return fail_bad_input(r.error().message);
    for (std::size_t i = 0; i < o.clear_s.size(); ++i)
      if (o.clear_s[i] == configured && r->unsafe[i] != r->live_unsafe) consistent = false;
    std::fprintf(stderr, "seed %llu: %s, %d alarm(s) while tracking\n", (unsigned long long)seed,
                 r->outcome.c_str(), r->live_unsafe + r->live_other);
    results.push_back(std::move(r).value());
  }
  print_table(o, results);
  const nlohmann::json summary = summarise(o, results);
  std::printf("offline count at the configured %.1f s %s the live count\n", configured,
              consistent ? "equals" : "DIFFERS FROM");
  if (!o.json_out.empty())
    if (Status s = write_json(o.json_out, summary); !s) return fail_bad_input(s.error().message);
  return consistent ? kExitOk : kExitInternal;
}

const RegisterCommand kExperimentAlarms{
    "experiment-alarms",
    "Alarms raised while tracking in headless scripted missions, against the unsafe-move "
    "hysteresis",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<AlarmExperimentOptions>();
      sub.add_option("--scene", o->scene, "scene name in assets/scenes or a JSON file")
          ->capture_default_str();
      sub.add_option("--first-seed", o->first_seed, "first simulator seed")
          ->capture_default_str()
          ->check(unsigned_up_to(UINT32_MAX));
      sub.add_option("--last-seed", o->last_seed, "last simulator seed")
          ->capture_default_str()
          ->check(unsigned_up_to(UINT32_MAX));
      sub.add_option("--hysteresis-s", o->clear_s,
                     "hysteresis values to evaluate (seconds, comma-separated)")
          ->delimiter(',')
          ->capture_default_str()
          ->check(finite_in(0, 600));
      sub.add_option("--json", o->json_out, "write the curve and per-seed counts as JSON");
      return [o] { return run_alarm_experiment(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
