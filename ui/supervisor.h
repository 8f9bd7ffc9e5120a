// Supervisor: the console's replay mode. Lists the archive's missions, loads
// the chosen one on a worker thread (reading and re-analysing its captures
// takes a moment) and then shows it in the same Console the operator used,
// driven by a ReplayPlayer instead of a live Mission.
#pragma once

#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "db/archived_mission.h"
#include "replay/replay_player.h"
#include "ui/console.h"
#include "ui/mission_list_view.h"

namespace nadir::ui {

struct SupervisorSetup {
  std::string archive_path;
  std::optional<std::int64_t> mission_id;  // open it straight away
  double start_at_s = 0;                   // where its replay starts
};

class Supervisor {
 public:
  explicit Supervisor(SupervisorSetup setup);
  ~Supervisor();

  void frame(double now_s, std::span<const Console::KeyPress> keys);
  bool quit_requested() const;
  void request_quit() { quit_ = true; }
  // "Nadir replay - Track - mission 3", or "Nadir replay - missions" on the list.
  std::string window_title() const;
  double fps() const;

 private:
  struct Loaded {
    std::unique_ptr<ReplayPlayer> player;
    std::string error;
  };
  struct Listed {
    std::vector<MissionSummary> missions;
    std::string error;
  };
  void poll_workers();
  void open_mission(std::int64_t id);

  SupervisorSetup setup_;
  std::future<Listed> listing_;
  std::future<Loaded> loading_;
  std::vector<MissionSummary> missions_;
  std::string status_;
  MissionListView list_;
  std::unique_ptr<ReplayPlayer> player_;
  std::unique_ptr<Console> console_;
  FpsCounter fps_;
  bool quit_ = false;
};

}  // namespace nadir::ui
