// nadir-cli sim-vehicle: the simulated UAV, winch and robot as their own
// process, speaking MAVLink 2 over UDP like an ArduPilot copter in GUIDED,
// stepping the world in real time (or --speed times faster). Point the
// console or `nadir-cli mission --sim --vehicle udp://...` at it.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>

#include "app/cli/command_registry.h"
#include "mission/mavlink/udp_socket.h"
#include "mission/sim/sim_autopilot.h"
#include "mission/sim/sim_devices.h"

namespace nadir::cli {
namespace {

struct SimVehicleOptions {
  std::string url = "udp://127.0.0.1:14550";
  std::string scene = "mission_default";
  std::uint64_t seed = 1;
  double speed = 1;
  std::string mode = "GUIDED";
  double telemetry_hz = 20;
  double duration_s = 0;
  bool lockstep = false;
};

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int run_sim_vehicle(const SimVehicleOptions& o) {
  if (!(o.speed > 0 && o.speed <= 20))
    return fail_bad_input("sim-vehicle: --speed must be in (0, 20]");
  if (auto mode = copter_mode_number(o.mode); !mode)
    return fail_bad_input("sim-vehicle: --mode: " + mode.error().message);
  auto endpoint = mavlink::parse_udp_url(o.url, mavlink::UdpMode::Connect);
  if (!endpoint) return fail_bad_input(endpoint.error().message);
  auto socket = mavlink::UdpSocket::open(*endpoint);
  if (!socket) return fail_bad_input(socket.error().message);
  auto world = build_sim_world({o.scene, o.seed, false});
  if (!world) return fail_bad_input("sim-vehicle: scene " + o.scene + ": " + world.error().message);
  SimAutopilotOptions options;
  options.mode = o.mode;
  options.telemetry_hz = o.telemetry_hz;
  options.lockstep = o.lockstep;
  SimAutopilot autopilot(std::move(world).value(), options);
  char speed[32];
  std::snprintf(speed, sizeof speed, "speed x%g", o.speed);
  std::fprintf(stderr,
               "sim-vehicle: scene %s seed %llu; ArduPilot copter (system %d) in %s, %s %s "
               "(local port %d), %s\n",
               o.scene.c_str(), (unsigned long long)o.seed, int(options.sysid), o.mode.c_str(),
               endpoint->mode == mavlink::UdpMode::Connect ? "sending to" : "listening on",
               o.url.c_str(), socket->local_port(), o.lockstep ? "lockstep" : speed);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const double start = wall_s();
  double last = start, running_s = 0;
  std::vector<std::uint8_t> datagram;
  while (!g_stop && (o.duration_s <= 0 || running_s < o.duration_s)) {
    socket->wait_readable(5);
    const double now = wall_s();
    for (int n = 0; n < 64 && socket->receive(datagram, 0); ++n)
      autopilot.on_datagram(datagram.data(), datagram.size(), now);
    // A process that was stopped (SIGSTOP) resumes where it was: the world
    // does not jump over the pause.
    const double dt = std::min(now - last, 0.1);
    autopilot.step(dt * o.speed);
    running_s += dt;
    last = now;
    autopilot.tick(now);
    for (const auto& d : autopilot.take_outgoing()) socket->send(d.data(), d.size());
    for (const std::string& line : autopilot.take_log())
      std::fprintf(stderr, "[%7.1f s] %s\n", autopilot.sim_time_s(), line.c_str());
  }
  const mavlink::ParserStats& s = autopilot.parser_stats();
  std::fprintf(
      stderr,
      "sim-vehicle: stopped after %.1f s running (simulated %.1f s); received %llu frames, "
      "dropped %llu\n",
      running_s, autopilot.sim_time_s(), (unsigned long long)s.frames,
      (unsigned long long)s.dropped());
  return kExitOk;
}

const RegisterCommand kSimVehicle{
    "sim-vehicle", "Run the simulated UAV, winch and robot as a MAVLink 2 vehicle over UDP",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<SimVehicleOptions>();
      sub.add_option("--mavlink", o->url,
                     "where the ground station listens (udp://HOST:PORT sends there; "
                     "udpin://HOST:PORT listens instead)")
          ->capture_default_str();
      sub.add_option("--scene", o->scene, "scene name in assets/scenes or a JSON file")
          ->capture_default_str();
      sub.add_option("--seed", o->seed, "simulator seed")->capture_default_str();
      sub.add_option("--speed", o->speed,
                     "simulated seconds per real second (tests; the ground station's timeouts "
                     "stay in real time)")
          ->capture_default_str();
      sub.add_option("--mode", o->mode, "flight mode at start (GUIDED, LOITER, ...)")
          ->capture_default_str();
      sub.add_option("--telemetry-hz", o->telemetry_hz,
                     "ATTITUDE, LOCAL_POSITION_NED and WINCH_STATUS rate")
          ->check(CLI::Range(1.0, 100.0))
          ->capture_default_str();
      sub.add_flag("--lockstep", o->lockstep,
                   "tests: advance the world only when the ground station asks (SIM_STEP), as "
                   "an in-process mission steps it");
      sub.add_option("--duration-s", o->duration_s, "stop after this long (0: until interrupted)")
          ->capture_default_str();
      return [o] { return run_sim_vehicle(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
