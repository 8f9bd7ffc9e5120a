// nadir-cli mission: a whole simulated mission, headless. With --auto a
// scripted operator plays; otherwise the operator answers on the terminal.
// The simulated clock is stepped by hand, so a run is deterministic and
// takes only as long as its rendering and analysis.
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/analysis_io.h"
#include "app/cli/archive_path.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "app/cli/mission_summary.h"
#include "db/archive_reader.h"
#include "db/digest.h"
#include "db/mission_loader.h"
#include "db/sqlite_mission_store.h"
#include "mission/auto_operator.h"
#include "mission/resume_point.h"
#include "mission/sim/linked_sim.h"
#include "mission/sim/sim_devices.h"
#include "mission/sim/sim_mission_info.h"
#include "mission/step_guidance.h"

namespace nadir::cli {
namespace {

struct MissionOptions {
  bool sim = false;
  bool automatic = false;
  std::string scene = "mission_default";
  std::uint64_t seed = 1;
  std::string db;
  std::string json_out;
  std::string operator_name = "operator";
  double max_time_s = 900;
  double rotation_deg = MissionConfig{}.rotation_deg;  // the turn between the two views
  int resurveys = 0;           // --auto: re-surveys when no site passes, before giving up
  std::int64_t resume_id = 0;  // continue this mission after a crash
  std::int64_t close_id = 0;   // end this mission as "interrupted"
  std::string vehicle;         // a MAVLink vehicle (udp://...) instead of the in-process one
  double link_wait_s = 30;
  std::string key_file;  // the archive's HMAC key
  // With a vehicle behind a link, the mission clock follows the vehicle's:
  // how far it moved this tick (the default: a fixed tick, as fast as it goes).
  std::function<double(double tick_s)> tick_dt;
  CLI::Option* operator_option = nullptr;
};

constexpr double kTickS = 0.1;

// The recorder for a mission: the archive's lock taken (a second recorder is
// refused at once), with its key if one is given.
Expected<std::unique_ptr<SqliteMissionStore>> open_store(const std::string& archive,
                                                         const MissionOptions& o) {
  SqliteStoreOptions options = recorder_store_options();
  if (!o.key_file.empty()) {
    auto key = read_key_file(o.key_file);
    if (!key) return key.error();
    options.key = std::move(key).value();
  }
  return SqliteMissionStore::open(archive, options);
}

void print_event(const MissionEvent& e) {
  if (e.text.empty()) return;  // bookkeeping (capture started, ...): the next line says it
  // A vehicle link prints its own events as they happen ("[link 12.3 s] ...").
  if (std::holds_alternative<ev::LinkReport>(e.what)) return;
  const EventKind kind = event_category(e.what);
  const char* tag = kind == EventKind::Alarm         ? "ALARM "
                    : kind == EventKind::Acknowledge ? "ack   "
                    : kind == EventKind::Override    ? "OVERRIDE "
                    : kind == EventKind::Decision    ? "op    "
                                                     : "      ";
  std::fprintf(stderr, "[%7.1f s] %-10s %s%s\n", e.t_s, mission_state_name(e.state), tag,
               e.text.c_str());
}

void print_guidance(const MissionModel& m) {
  const StepGuidance g = step_guidance(m);
  std::fprintf(stderr, "  >> %s: %s\n", g.title.c_str(), g.instruction.c_str());
  for (const std::string& b : g.blocking) std::fprintf(stderr, "     blocked: %s\n", b.c_str());
  if (!g.next.empty()) std::fprintf(stderr, "     next: %s\n", g.next.c_str());
}

// The terminal operator: one command a line. Returns false when input ended.
bool ask_operator(Mission& mission, SimDevices& sim) {
  const MissionModel& m = mission.model();
  const StepGuidance g = step_guidance(m);
  std::fprintf(stderr,
               "  [Enter] %s | ack | cell R C | override REASON | drive F T | wait S | "
               "finish | abort REASON | help\n> ",
               g.primary_label.empty() ? "wait" : g.primary_label.c_str());
  std::string line;
  if (!std::getline(std::cin, line)) return false;
  std::istringstream in(line);
  std::string command;
  in >> command;
  std::string rest;
  std::getline(in >> std::ws, rest);
  if (command.empty()) {
    if (!mission.confirm()) mission.update();
  } else if (command == "ack") {
    mission.acknowledge_all();
  } else if (command == "cell") {
    int r = -1, c = -1;
    std::istringstream(rest) >> r >> c;
    if (!mission.choose_cell(r, c)) std::fprintf(stderr, "  cannot choose cell %d %d now\n", r, c);
  } else if (command == "override") {
    if (!mission.override_site(rest))
      std::fprintf(stderr, "  override needs a reason and a site\n");
  } else if (command == "finish") {
    // Enter finishes only with the tag in view and no warning open; this is
    // the explicit decision despite them (recorded with them).
    if (!mission.finish() && !mission.finish_despite_concerns())
      std::fprintf(stderr, "  the mission can only be finished while tracking\n");
  } else if (command == "abort") {
    mission.abort(rest.empty() ? "operator abort" : rest);
  } else if (command == "drive") {
    double f = 0, t = 0;
    std::istringstream(rest) >> f >> t;
    sim.drive_robot(f, t);
  } else if (command != "wait") {
    std::fprintf(stderr,
                 "  commands: Enter = primary action; ack; cell R C; override REASON; "
                 "drive FORWARD_M_S TURN_DEG_S; wait SECONDS; finish (despite open "
                 "warnings or a lost tag); abort REASON\n");
  }
  return true;
}

int drive_mission(Mission& mission, SimDevices& sim, ManualClock& clock, SqliteMissionStore& store,
                  const MissionOptions& o, const std::string& archive);
int finish_mission(Mission& mission, SqliteMissionStore& store, const MissionOptions& o,
                   const std::string& archive, const nlohmann::json& sim_truth);
int run_linked_mission(const MissionOptions& o);
int resume_mission(const MissionOptions& o);
int close_interrupted(const MissionOptions& o);

int run_mission(const MissionOptions& o) {
  if (Status s = check_archive_to_write(o.db.empty() ? default_archive_path() : o.db); !s)
    return fail_bad_input(s.error().message);
  if (Status s = check_output_paths({o.json_out}); !s) return fail_bad_input(s.error().message);
  if (o.resume_id != 0 && o.close_id != 0)
    return fail_bad_input("mission: --resume and --close-interrupted exclude each other");
  if (o.close_id != 0) return close_interrupted(o);
  if (!o.sim)
    return fail_bad_input(
        "mission: only simulated missions run headless; pass --sim "
        "(real devices are driven from the console: nadir --help)");
  if (!o.vehicle.empty()) return run_linked_mission(o);
  if (o.resume_id != 0) return resume_mission(o);
  auto sim = SimDevices::create({o.scene, o.seed, false});
  if (!sim) return fail_bad_input(sim.error().message);
  const std::string archive = o.db.empty() ? default_archive_path() : o.db;
  if (Status s = ensure_parent_directory(archive); !s) return fail_bad_input(s.error().message);
  auto store = open_store(archive, o);
  if (!store) return fail_bad_input(store.error().message);

  ManualClock clock;
  MissionConfig config;
  config.operator_name = o.operator_name;
  config.rotation_deg = o.rotation_deg;
  if (o.automatic) config.control_period_s = 0.5;  // fewer rendered frames, same decisions
  Mission mission((*sim)->devices(), **store, clock, config, /*synchronous_work=*/true);
  const MissionInfo info = sim_mission_info("sim", o.scene, o.seed, config, **sim);
  if (Status s = mission.open(info); !s) return fail_bad_input(s.error().message);

  return drive_mission(mission, **sim, clock, **store, o, archive);
}

// Runs an opened (or resumed) mission to its end, printing each step.
int drive_mission(Mission& mission, SimDevices& sim, ManualClock& clock, SqliteMissionStore& store,
                  const MissionOptions& o, const std::string& archive) {
  SimDevices* devices = &sim;
  AutoOperatorScript script;
  script.max_resurveys = o.resurveys;
  AutoOperator auto_operator(
      mission, [devices](double f, double t) { devices->drive_robot(f, t); }, script);
  std::size_t printed = 0;
  MissionState shown = MissionState::Aborted;
  while (!is_terminal(mission.model().state)) {
    for (; printed < mission.model().log.size(); ++printed)
      print_event(mission.model().log[printed]);
    if (mission.model().state != shown) {
      shown = mission.model().state;
      print_guidance(mission.model());
    }
    if (mission.model().t_s > o.max_time_s) {
      mission.abort("time limit of " + std::to_string(int(o.max_time_s)) + " s reached");
      break;
    }
    if (o.automatic) {
      auto_operator.act();
    } else {
      const StepGuidance g = step_guidance(mission.model());
      const bool operator_turn =
          g.primary_enabled || !mission.model().alarms.unacknowledged().empty();
      if (operator_turn && !ask_operator(mission, sim)) mission.abort("operator input closed");
    }
    clock.advance(o.tick_dt ? o.tick_dt(kTickS) : kTickS);
    mission.update();  // stops the mission itself when the archive cannot be written
  }
  for (; printed < mission.model().log.size(); ++printed) print_event(mission.model().log[printed]);
  nlohmann::json truth = nullptr;  // the simulator's, beside what the mission concluded
  if (const auto touchdown = sim.touchdown_truth()) {
    const Eigen::Vector3d& at = touchdown->base_center_m;
    truth = {{"touchdown_m", {at.x(), at.y(), at.z()}}, {"tilt_deg", touchdown->tilt_deg}};
  }
  return finish_mission(mission, store, o, archive, truth);
}

// The touch-down's horizontal offset from the chosen site's world centre
// (null without a site): the scatter the site choice allows for.
nlohmann::json with_touchdown_offset(nlohmann::json truth, const nlohmann::json& site) {
  truth["touchdown_offset_m"] = nullptr;
  if (site.is_object() && site.contains("world_m") && truth.contains("touchdown_m")) {
    const nlohmann::json &at = truth["touchdown_m"], &centre = site["world_m"];
    truth["touchdown_offset_m"] = std::hypot(at[0].get<double>() - centre[0].get<double>(),
                                             at[1].get<double>() - centre[1].get<double>());
  }
  return truth;
}

// The summary, and the exit code: 1 unless the mission completed and every
// record of it is in the archive. A write failure is the last line.
int finish_mission(Mission& mission, SqliteMissionStore& store, const MissionOptions& o,
                   const std::string& archive, const nlohmann::json& sim_truth) {
  const Status flushed = store.flush_for(store.last_error().empty() ? 30.0 : 2.0);
  nlohmann::json summary = summary_json(mission, archive);
  if (!sim_truth.is_null())
    summary["sim_truth"] = with_touchdown_offset(sim_truth, summary["site"]);
  if (!flushed) {
    summary["outcome"] = "interrupted";
    summary["archive_error"] = flushed.error().message;
  }
  print_summary(summary);
  if (!o.json_out.empty())
    if (Status s = write_json(o.json_out, summary); !s) return fail_bad_input(s.error().message);
  if (!flushed) {
    std::fprintf(stderr,
                 "nadir-cli: mission %lld stopped: the archive could not be written (%s); it "
                 "holds the mission up to record %llu, in progress (nadir-cli mission --db %s "
                 "--close-interrupted %lld once it can be written)\n",
                 (long long)mission.mission_id(), store.last_error().c_str(),
                 (unsigned long long)store.durable_sequence(), archive.c_str(),
                 (long long)mission.mission_id());
    return kExitInternal;
  }
  return mission.model().state == MissionState::Done ? kExitOk : kExitInternal;
}

// The simulated cameras here, the vehicle behind a MAVLink link (sim-vehicle),
// the mission on the vehicle's clock.
int run_linked_mission(const MissionOptions& o) {
  if (o.resume_id != 0)
    return fail_bad_input("mission: --resume with --vehicle is not supported yet");
  mavlink::MavlinkLinkOptions link_options;
  const double opened_s = mavlink::MavlinkVehicleLink::now_s();
  link_options.on_event = [opened_s](const VehicleLinkEvent& e) {
    std::fprintf(stderr, "%s\n", link_event_line(e, opened_s).c_str());
  };
  std::fprintf(stderr, "Waiting for the vehicle on %s ...\n", o.vehicle.c_str());
  auto linked = open_linked_sim(o.vehicle, {o.scene, o.seed, false}, link_options, o.link_wait_s);
  if (!linked) return fail_bad_input(linked.error().message);
  const std::string archive = o.db.empty() ? default_archive_path() : o.db;
  if (Status s = ensure_parent_directory(archive); !s) return fail_bad_input(s.error().message);
  auto store = open_store(archive, o);
  if (!store) return fail_bad_input(store.error().message);
  ManualClock clock;
  MissionConfig config;
  config.operator_name = o.operator_name;
  config.rotation_deg = o.rotation_deg;
  if (o.automatic) config.control_period_s = 0.5;
  Mission mission(linked->devices->devices(), **store, clock, config, /*synchronous_work=*/true);
  const MissionInfo info =
      sim_mission_info("sim-vehicle", o.scene, o.seed, config, *linked->devices);
  if (Status s = mission.open(info); !s) return fail_bad_input(s.error().message);
  LinkedMissionClock vehicle_clock(*linked->link);
  MissionOptions linked_options = o;
  linked_options.tick_dt = [&vehicle_clock](double tick_s) {
    return vehicle_clock.next_dt_s(tick_s);
  };
  return drive_mission(mission, *linked->devices, clock, **store, linked_options, archive);
}

// A mission the archive still has as in progress, or why it cannot continue.
Expected<RecordedMission> load_open_mission(const std::string& archive, std::int64_t id) {
  auto reader = ArchiveReader::open(archive);
  if (!reader) return reader.error();
  auto mission = load_recorded_mission(*reader, id);
  if (!mission) return mission.error();
  if (mission->outcome != "in progress")
    return Error{"mission " + std::to_string(id) + " in " + archive + " has already ended (" +
                 mission->outcome + "); only a mission in progress can be resumed or closed"};
  return mission;
}

MissionConfig config_of(const MissionModel& m, const MissionOptions& o) {
  MissionConfig config;
  config.operator_name =
      o.operator_option && o.operator_option->count() > 0 ? o.operator_name : m.operator_name;
  if (o.automatic) config.control_period_s = 0.5;  // as the original run
  config.analysis = m.analysis_params;
  config.rotation_deg = m.rotation_deg;
  return config;
}

int resume_mission(const MissionOptions& o) {
  const std::string archive = o.db.empty() ? default_archive_path() : o.db;
  auto recorded = load_open_mission(archive, o.resume_id);
  if (!recorded) return fail_bad_input(recorded.error().message);
  for (const std::string& problem : recorded->problems)
    std::fprintf(stderr, "nadir-cli: resume: %s\n", problem.c_str());
  const MissionModel restored = final_model(*recorded);
  const MissionConfig config = config_of(restored, o);

  auto store = open_store(archive, o);
  if (!store) return fail_bad_input(store.error().message);
  if (is_terminal(restored.state)) {
    // The recorder died between the last transition and closing the mission.
    const std::string outcome = restored.state == MissionState::Done ? "completed" : "aborted";
    if (Status s = (*store)->end_mission(o.resume_id, outcome, wall_time_utc_now()); !s)
      return fail_bad_input(s.error().message);
    std::fprintf(stderr, "Mission %lld had reached %s; closed as %s\n", (long long)o.resume_id,
                 mission_state_name(restored.state), outcome.c_str());
    return restored.state == MissionState::Done ? kExitOk : kExitInternal;
  }

  auto sim = SimDevices::create({recorded->info.scene, recorded->info.seed, false});
  if (!sim) return fail_bad_input(sim.error().message);
  // A real UAV and robot would still be where the mission left them; the
  // restarted simulator is put back there.
  (*sim)->restore(resume_point(*recorded));
  ManualClock clock;
  Mission mission((*sim)->devices(), **store, clock, config, /*synchronous_work=*/true);
  std::fprintf(stderr, "Resuming mission %lld in %s at %.1f s\n", (long long)o.resume_id,
               mission_state_name(restored.state), restored.t_s);
  if (Status s = mission.resume(*recorded); !s) return fail_bad_input(s.error().message);
  return drive_mission(mission, **sim, clock, **store, o, archive);
}

// An explicit operator decision: the mission will not be continued.
int close_interrupted(const MissionOptions& o) {
  const std::string archive = o.db.empty() ? default_archive_path() : o.db;
  auto recorded = load_open_mission(archive, o.close_id);
  if (!recorded) return fail_bad_input(recorded.error().message);
  const MissionModel last = final_model(*recorded);
  auto store = open_store(archive, o);
  if (!store) return fail_bad_input(store.error().message);
  const std::string who = o.operator_option && o.operator_option->count() > 0
                              ? o.operator_name
                              : recorded->info.operator_name;
  MissionEvent e;
  e.t_s = last.t_s;
  e.wall_time_utc = wall_time_utc_now();
  e.state = last.state;
  e.text = who + " closed the interrupted mission without resuming it";
  e.what = ev::OperatorDecision{ev::Decision::CloseInterrupted, ""};
  (*store)->record_event(o.close_id, encode_event(e));
  if (Status s = (*store)->end_mission(o.close_id, "interrupted", e.wall_time_utc); !s)
    return fail_bad_input(s.error().message);
  std::fprintf(stderr, "Mission %lld closed as interrupted (last state %s)\n",
               (long long)o.close_id, mission_state_name(e.state));
  return kExitOk;
}

const RegisterCommand kMission{
    "mission", "Run a whole mission headless on the simulator",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<MissionOptions>();
      sub.add_flag("--sim", o->sim, "use the built-in simulator (required headless)");
      sub.add_option("--scene", o->scene, "scene name in assets/scenes or a JSON file")
          ->capture_default_str();
      sub.add_option("--seed", o->seed, "simulator seed")
          ->capture_default_str()
          ->check(unsigned_up_to(UINT64_MAX));
      sub.add_option("--db", o->db, "mission archive (default: " + default_archive_path() + ")");
      sub.add_flag("--auto", o->automatic, "a scripted operator plays the mission");
      o->operator_option =
          sub.add_option("--operator", o->operator_name, "operator name")->capture_default_str();
      sub.add_option("--json", o->json_out, "write the summary as JSON to a file, or - for stdout");
      sub.add_option("--rotation-deg", o->rotation_deg,
                     "yaw change between the two views; under twice the cable detector's blind "
                     "cone (10 deg) the mission adds an extra view")
          ->capture_default_str()
          ->check(positive_up_to(180));
      sub.add_option("--resurveys", o->resurveys,
                     "--auto: when no site passes, fly over the place that came nearest and "
                     "survey again, up to N times (0: give up, outcome no_safe_site)")
          ->capture_default_str()
          ->check(CLI::Range(0, 10));
      sub.add_option("--max-time-s", o->max_time_s, "abort after this much mission time")
          ->capture_default_str()
          ->check(positive_up_to(86400));
      sub.add_option("--resume", o->resume_id,
                     "continue mission ID of --db, recorded as in progress (after a crash), "
                     "from its last state")
          ->check(integer_in(1, INT64_MAX));
      sub.add_option("--close-interrupted", o->close_id,
                     "end mission ID of --db, recorded as in progress, as \"interrupted\"")
          ->check(integer_in(1, INT64_MAX));
      sub.add_option("--vehicle", o->vehicle,
                     "fly a MAVLink 2 vehicle over UDP instead of the in-process one: "
                     "udp://HOST:PORT listens there (as QGroundControl on 14550); with --sim the "
                     "simulator's cameras render from the pose it reports (nadir-cli sim-vehicle)");
      sub.add_option("--key-file", o->key_file,
                     "key the archive's tamper evidence with this secret (HMAC-SHA-256; 16 "
                     "bytes to 4 KiB); an archive created with a key needs it for every "
                     "recording and for verify");
      sub.add_option("--link-wait-s", o->link_wait_s,
                     "with --vehicle: how long to wait for the vehicle's first heartbeat")
          ->capture_default_str()
          ->check(finite_in(0, 3600));
      return [o] { return run_mission(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
