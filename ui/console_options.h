// The console's command line (`nadir --help`) and where its archive lives by
// default, kept apart from the window so both are unit-tested.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace nadir::ui {

struct ConsoleOptions {
  std::string scene = "mission_default";
  std::uint64_t seed = 1;
  std::string db_path;  // empty: default_archive_path()
  std::string operator_name = "operator";
  // A MAVLink 2 vehicle over UDP instead of the in-process one:
  // udp://HOST:PORT listens there (as QGroundControl on 14550), udpout://
  // sends. Without real cameras, the simulator's render from its pose
  // (nadir-cli sim-vehicle on the other end).
  std::string vehicle;
  // A real nadir camera ("/dev/videoN") or a folder of frames for the Track
  // step; the rest of the mission stays simulated unless --vehicle is given.
  std::string nadir_camera;
  double nadir_hfov_deg = 60;
  // A real stereo rig for the captures: its calibration and the left/right
  // cameras ("/dev/videoN") or folders of frames.
  std::string stereo_calib, left_camera, right_camera;
  // Its matcher (engine/stereo/stereo_settings.h): "chosen", "chessboard" to
  // check the rig on its calibration board, keys, near= / far= (m).
  std::string stereo_settings = "chosen";
  std::string replay_db;             // supervisor mode: the archive to replay
  std::int64_t replay_mission = -1;  // open this mission at once (-1: the list first)
  double replay_at_s = 0;            // where its replay starts
  int frames = 0;                    // exit after this many frames (tests); 0 = run until closed
  int width = 1600, height = 900;
};

// Parses argv. nullopt and `exit_code` set when the program should exit now
// (--help: 0, bad arguments: 2), with the message already printed.
std::optional<ConsoleOptions> parse_console_options(int argc, const char* const* argv,
                                                    int& exit_code);

// $XDG_DATA_HOME/nadir/missions.db, else $HOME/.local/share/nadir/missions.db,
// else ./missions.db. Pass the environment's values (null when unset).
std::string default_archive_path(const char* xdg_data_home, const char* home);

}  // namespace nadir::ui
