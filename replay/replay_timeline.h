// ReplayTimeline: a recorded mission on a timeline. The model at any mission
// time is the recorded events up to that time applied with the mission's own
// reducer (mission_reducer.h): replay is not a second interpretation of the
// archive. Snapshots of the model every few thousand events keep seeking
// anywhere fast (the cost is bounded by the snapshot spacing, not the
// mission's length).
#pragma once

#include <cstddef>
#include <vector>

#include "mission/mission_model.h"
#include "mission/recorded_mission.h"

namespace nadir {

// One stretch of the mission spent in one state (the timeline's bands).
struct StateBand {
  MissionState state = MissionState::Idle;
  double from_s = 0, to_s = 0;
};

class ReplayTimeline {
 public:
  explicit ReplayTimeline(RecordedMission mission, std::size_t snapshot_every = 2048);

  const RecordedMission& mission() const { return mission_; }
  // Records that could not be read (see RecordedMission::problems).
  const std::vector<std::string>& problems() const { return mission_.problems; }
  double duration_s() const { return duration_s_; }
  // Times of the events the log shows, in recording order (timeline ticks).
  std::vector<double> event_times() const;
  const std::vector<StateBand>& state_bands() const { return bands_; }

  // The model after the first `count` events (clamped to the number of events).
  MissionModel model_after(std::size_t count) const;
  // What the operator saw at mission time t_s: every event up to t_s applied,
  // and t_s as the model's time (clamped to [0, duration_s]).
  MissionModel model_at(double t_s) const;
  // How many events happened at or before t_s.
  std::size_t events_until(double t_s) const;

 private:
  RecordedMission mission_;
  std::size_t snapshot_every_;
  std::vector<MissionModel> snapshots_;  // snapshots_[k]: after k * snapshot_every_ events
  double duration_s_ = 0;
  std::vector<StateBand> bands_;
};

}  // namespace nadir
