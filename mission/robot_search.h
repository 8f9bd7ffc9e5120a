// The search for a lost robot: the UAV first holds over the robot's last
// fix, then, after a while, flies an expanding square centred there (legs
// of spacing, 2 x spacing, 2 x spacing, 3 x spacing, ... turning right),
// every waypoint within the radius, and comes back to the centre. It only
// plans: the mission sends each move through VehicleLink::command_move_to,
// only while the link takes commands, and records each leg as an event.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mission/mission_config.h"
#include "mission/mission_events.h"
#include "mission/robot_cell.h"

namespace nadir {

// The pattern's waypoints (world frame) around the centre, in flying order:
// an expanding square whose corners beyond radius_m are pulled onto that
// circle, then the centre again. Empty for a non-positive spacing.
std::vector<WorldPoint> expanding_square(WorldPoint centre, double spacing_m, double radius_m);

class RobotSearch {
 public:
  explicit RobotSearch(const MissionConfig& config) : config_(config) {}

  // What the mission must do now: record `event` (with `text`), and send
  // the UAV to the event's target when `move` is set.
  struct Action {
    std::optional<ev::RobotSearch> event;
    std::string text;
    bool move = false;
    WorldPoint target;  // when `move`
  };

  // The robot was lost at `t_s`; hold over `centre`.
  Action start(double t_s, WorldPoint centre);
  // Advances the hold or the current leg. A move is only asked for when the
  // link takes commands (link_usable); until then the step waits.
  Action update(double t_s, const VehiclePoseRecord& uav, bool link_usable);
  // The marker is back, or the operator took over: the search ends.
  Action stop(const std::string& why);
  bool active() const {
    return phase_ != ev::SearchPhase::None && phase_ != ev::SearchPhase::Ended;
  }

 private:
  Action leg_action(int leg, const std::string& text);

  const MissionConfig& config_;
  ev::SearchPhase phase_ = ev::SearchPhase::None;
  WorldPoint centre_;
  std::vector<WorldPoint> waypoints_;
  int leg_ = 0;                 // 0 while holding
  bool move_sent_ = false;      // the current target was commanded
  double phase_started_s_ = 0;  // hold start, or when the current leg was sent
};

}  // namespace nadir
