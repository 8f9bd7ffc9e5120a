// Unsafe-move alarms by episode, not by cell (ISA-18.2 / EEMUA 191): an
// episode begins when the tracked robot reaches a cell with an unsafe move
// and raises one alarm naming the hazard; it ends, and its alarm clears,
// only once the robot has been on cells whose every move is safe for
// clear_after_s (the hysteresis). Wandering along a hazard raises nothing
// more. A function of the model alone, so an experiment can replay it over
// recorded missions with other hysteresis values.
#pragma once

#include <deque>
#include <optional>
#include <string>

#include "mission/mission_model.h"

namespace nadir {

struct EpisodeStep {
  enum class Kind { None, Raise, Clear };
  Kind kind = Kind::None;
  std::string text;  // the alarm's sentence (Raise) or why it cleared (Clear)
};

class UnsafeMoveEpisodes {
 public:
  explicit UnsafeMoveEpisodes(double clear_after_s) : clear_after_s_(clear_after_s) {}

  // Right after a track sample was applied to the model (m.track.back()).
  // Samples without the marker neither raise nor clear.
  EpisodeStep observe(const MissionModel& m);
  bool in_episode() const { return in_episode_; }
  // The robot's direction of travel (compass bearing) from its recent fixes.
  std::optional<double> heading_deg() const;
  void reset();

 private:
  struct Fix {
    double t_s, east_m, north_m;
  };
  double clear_after_s_;
  bool in_episode_ = false;
  double safe_since_s_ = -1;
  std::deque<Fix> fixes_;
};

}  // namespace nadir
