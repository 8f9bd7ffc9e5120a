// The console's options with CLI11.
#include "ui/console_options.h"

#include <CLI/CLI.hpp>

#include "engine/stereo/stereo_settings.h"

namespace nadir::ui {

std::optional<ConsoleOptions> parse_console_options(int argc, const char* const* argv,
                                                    int& exit_code) {
  ConsoleOptions o;
  CLI::App app{
      "nadir: the operator console. Guides a simulated (or real) mission step by step: "
      "captures, rotation, site choice, lowering and tracking, recorded in an archive."};
  app.add_option("--scene", o.scene, "Simulated scene: a name in assets/scenes or a JSON file")
      ->capture_default_str();
  app.add_option("--seed", o.seed, "Simulator seed")->capture_default_str();
  app.add_option("--db", o.db_path,
                 "Mission archive (SQLite); default $XDG_DATA_HOME/nadir/missions.db");
  app.add_option("--operator", o.operator_name, "Operator name stored with every decision")
      ->capture_default_str();
  app.add_option("--vehicle", o.vehicle,
                 "Fly a MAVLink 2 vehicle over UDP: udp://HOST:PORT listens there (QGroundControl "
                 "listens on 0.0.0.0:14550), udpout://HOST:PORT sends; e.g. nadir-cli sim-vehicle")
      ->check([](const std::string& url) -> std::string {
        for (const char* scheme : {"udp://", "udpin://", "udpout://"})
          if (url.rfind(scheme, 0) == 0) return "";
        return "expected udp://HOST:PORT (or udpin://, udpout://)";
      });
  app.add_option("--nadir-camera", o.nadir_camera,
                 "Track with this camera: /dev/videoN (V4L2) or a folder of frames");
  app.add_option("--nadir-hfov-deg", o.nadir_hfov_deg, "Its horizontal field of view")
      ->check(CLI::Range(5.0, 170.0))
      ->capture_default_str();
  auto* calib = app.add_option("--stereo-calib", o.stereo_calib,
                               "Capture with a real stereo rig: its calibration (OpenCV YAML)");
  auto* left = app.add_option("--left", o.left_camera, "Left camera: /dev/videoN or a folder");
  auto* right = app.add_option("--right", o.right_camera, "Right camera: /dev/videoN or a folder");
  app.add_option("--stereo-settings", o.stereo_settings,
                 "With --stereo-calib: the matcher, a name (chosen, chessboard) and/or "
                 "key=value;... (near=, far= the depth range, m)")
      ->check([](const std::string& spec) -> std::string {
        auto parsed = parse_stereo_settings(spec);
        return parsed ? "" : parsed.error().message;
      })
      ->needs(calib)
      ->capture_default_str();
  calib->needs(left)->needs(right);
  left->needs(calib)->needs(right);
  right->needs(calib)->needs(left);
  app.add_option("--replay", o.replay_db,
                 "Supervisor mode: open this archive's mission list and replay a mission")
      ->check(CLI::ExistingFile);
  app.add_option("--mission", o.replay_mission, "With --replay: open this mission at once")
      ->check(CLI::PositiveNumber);
  app.add_option("--at", o.replay_at_s, "With --mission: start the replay at this mission time (s)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--frames", o.frames, "Exit after N frames (tests and benchmarks)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--width", o.width, "Window width")->check(CLI::Range(320, 8192));
  app.add_option("--height", o.height, "Window height")->check(CLI::Range(240, 8192));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    exit_code = app.exit(e) == 0 ? 0 : 2;
    return std::nullopt;
  }
  return o;
}

std::string default_archive_path(const char* xdg_data_home, const char* home) {
  if (xdg_data_home && *xdg_data_home) return std::string(xdg_data_home) + "/nadir/missions.db";
  if (home && *home) return std::string(home) + "/.local/share/nadir/missions.db";
  return "missions.db";
}

}  // namespace nadir::ui
