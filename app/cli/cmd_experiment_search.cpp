// nadir-cli experiment-search: does the UAV's search find a robot driven out
// of the nadir camera's view? For each heading and distance the simulated
// mission is flown to Track, the robot is turned to the heading and driven
// away at --speed-m-s faster than the centering follows, then stopped; the
// mission declares it lost, holds, flies its pattern (mission/robot_search.h)
// and either sees the marker again or says the search found nothing. The
// truth is the simulator's: the robot is where it was driven.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/analysis_io.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "mission/auto_operator.h"
#include "mission/memory_store.h"
#include "mission/sim/sim_devices.h"
#include "mission/sim/sim_mission_info.h"

namespace nadir::cli {
namespace {

struct SearchExperimentOptions {
  std::string scene = "flat_no_cables";
  std::uint64_t seed = 3;
  int headings = 8;  // evenly spaced from the robot's heading at touch-down
  std::vector<double> distances_m = {1.0, 2.0, 2.5, 3.0};
  double speed_m_s = 1.0;
  std::string json_out;
};

struct SearchCase {
  double turn_deg = 0, distance_m = 0;
  bool lost = false, found = false;
  int legs = 0;                // search legs flown
  double lost_to_found_s = 0;  // mission time from ROBOT LOST to the marker
  std::string end;             // "found", "search exhausted", "not lost", ...
};

// One case: its own mission from the start (the robot and UAV back where
// a mission leaves them at touch-down).
Expected<SearchCase> run_case(const SearchExperimentOptions& o, double turn_deg,
                              double distance_m) {
  auto sim = SimDevices::create({o.scene, o.seed, false});
  if (!sim) return sim.error();
  MemoryMissionStore store;
  ManualClock clock;
  MissionConfig config;
  config.control_period_s = 0.2;
  Mission mission((*sim)->devices(), store, clock, config, /*synchronous_work=*/true);
  if (Status s = mission.open(sim_mission_info("experiment", o.scene, o.seed, config, **sim)); !s)
    return s.error();
  const MissionModel& m = mission.model();
  SimDevices* devices = sim->get();
  const auto run_s = [&](double s) {
    for (int i = 0; i < int(s / 0.1 + 0.5); ++i) {
      clock.advance(0.1);
      mission.update();
    }
  };
  AutoOperator op(mission, nullptr);
  while (m.state != MissionState::Track && !is_terminal(m.state) && m.t_s < 600) {
    op.act();
    run_s(0.1);
  }
  SearchCase c;
  c.turn_deg = turn_deg;
  c.distance_m = distance_m;
  if (m.state != MissionState::Track) return Error{"the mission did not reach Track: " + m.outcome};
  run_s(2);
  devices->drive_robot(0, 90);
  run_s(turn_deg / 90);
  devices->drive_robot(o.speed_m_s, 0);
  run_s(distance_m / o.speed_m_s);
  devices->drive_robot(0, 0);
  for (int i = 0; i < 50 && !m.robot_lost; ++i) run_s(0.1);
  c.lost = m.robot_lost;
  const double lost_s = m.t_s;
  while (m.robot_lost && m.search.phase != ev::SearchPhase::Exhausted && m.t_s < lost_s + 180)
    run_s(0.1);
  c.found = c.lost && !m.robot_lost;
  c.legs = m.search.leg;
  c.lost_to_found_s = c.found ? m.t_s - lost_s : 0;
  c.end = !c.lost                                        ? "not lost (still in view)"
          : c.found                                      ? "found"
          : m.search.phase == ev::SearchPhase::Exhausted ? "search exhausted"
                                                         : "still searching";
  return c;
}

nlohmann::json to_json(const SearchExperimentOptions& o, const std::vector<SearchCase>& cases) {
  nlohmann::json rows = nlohmann::json::array();
  for (const SearchCase& c : cases)
    rows.push_back({{"turn_deg", c.turn_deg},
                    {"distance_m", c.distance_m},
                    {"lost", c.lost},
                    {"found", c.found},
                    {"legs", c.legs},
                    {"lost_to_found_s", c.lost_to_found_s},
                    {"end", c.end}});
  return {{"scene", o.scene},
          {"seed", o.seed},
          {"speed_m_s", o.speed_m_s},
          {"search_radius_m", MissionConfig{}.search_radius_m},
          {"cases", rows}};
}

int run_search_experiment(const SearchExperimentOptions& o) {
  if (Status s = check_output_paths({o.json_out}); !s) return fail_bad_input(s.error().message);
  std::vector<SearchCase> cases;
  std::printf("turn_deg  distance_m  end                       legs  lost->found_s\n");
  for (int h = 0; h < o.headings; ++h) {
    for (double d : o.distances_m) {
      const double turn = 360.0 * h / o.headings;
      std::fprintf(stderr, "case %zu of %zu: turn %.0f deg, %.1f m\n", cases.size() + 1,
                   std::size_t(o.headings) * o.distances_m.size(), turn, d);
      auto c = run_case(o, turn, d);
      if (!c) return fail_bad_input(c.error().message);
      std::printf("%8.0f  %10.1f  %-24s  %4d  %13.1f\n", c->turn_deg, c->distance_m, c->end.c_str(),
                  c->legs, c->lost_to_found_s);
      cases.push_back(std::move(c).value());
    }
  }
  for (double d : o.distances_m) {
    int lost = 0, found = 0;
    for (const SearchCase& c : cases)
      if (c.distance_m == d) lost += c.lost, found += c.found;
    std::printf("%.1f m: found again %d of %d lost\n", d, found, lost);
  }
  if (!o.json_out.empty())
    if (Status s = write_json(o.json_out, to_json(o, cases)); !s)
      return fail_bad_input(s.error().message);
  return kExitOk;
}

const RegisterCommand kExperimentSearch{
    "experiment-search",
    "Is a robot driven out of the nadir camera's view found again by the UAV's search?",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<SearchExperimentOptions>();
      sub.add_option("--scene", o->scene, "scene name in assets/scenes or a JSON file")
          ->capture_default_str();
      sub.add_option("--seed", o->seed, "simulator seed")
          ->capture_default_str()
          ->check(unsigned_up_to(UINT32_MAX));
      sub.add_option("--headings", o->headings, "headings to drive in, evenly spaced")
          ->capture_default_str()
          ->check(integer_in(1, 36));
      sub.add_option("--distances-m", o->distances_m, "distances to drive (m, comma-separated)")
          ->delimiter(',')
          ->capture_default_str()
          ->check(finite_in(0.1, 10));
      sub.add_option("--speed-m-s", o->speed_m_s, "the robot's speed while driven away")
          ->capture_default_str()
          ->check(finite_in(0.1, 2));
      sub.add_option("--json", o->json_out, "write the cases as JSON");
      return [o] { return run_search_experiment(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
