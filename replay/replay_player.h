// ReplayPlayer: a recorded mission played back on its timeline. It is a
// MissionControl like the live Mission, so the console draws replay with the
// same views; every operator command is refused (read-only).
#pragma once

#include <cstdint>
#include <string>

#include "mission/mission_control.h"
#include "replay/replay_timeline.h"

namespace nadir {

class ReplayPlayer final : public MissionControl {
 public:
  explicit ReplayPlayer(ReplayTimeline timeline);

  // Playback. Speeds outside [0.25, 16] are clamped.
  void set_time(double t_s);
  double time_s() const { return t_s_; }
  double duration_s() const { return timeline_.duration_s(); }
  void set_playing(bool playing) { playing_ = playing; }
  bool playing() const { return playing_; }
  void set_speed(double speed);
  double speed() const { return speed_; }
  // Advances by wall_dt_s x speed while playing; stops at the end.
  void advance(double wall_dt_s);
  // The first event strictly after / before the current time (stays put
  // when there is none). The event jumped to is remembered for the views.
  void next_event();
  void previous_event();
  // The event the last next/previous jump landed on (null before any jump
  // or after the time was set otherwise).
  const MissionEvent* jumped_to() const { return jumped_to_; }

  const ReplayTimeline& timeline() const { return timeline_; }

  // MissionControl: the model as the operator saw it at time_s().
  const MissionModel& model() const override;
  std::int64_t mission_id() const override { return timeline_.mission().id; }
  bool live() const override { return false; }
  std::string store_error() const override { return ""; }
  bool confirm() override { return false; }
  bool choose_cell(int, int) override { return false; }
  bool override_site(const std::string&) override { return false; }
  bool acknowledge(int) override { return false; }
  bool acknowledge_all() override { return false; }
  bool abort(const std::string&) override { return false; }
  const AnalysisParams& analysis_params() const override { return model().analysis_params; }
  bool set_analysis_params(const AnalysisParams&) override { return false; }
  std::string operator_name() const override { return model().operator_name; }
  bool set_operator_name(const std::string&) override { return false; }

 private:
  void jump_to(const MissionEvent* event);

  ReplayTimeline timeline_;
  std::vector<const MissionEvent*> logged_;  // the events the log shows, in order
  const MissionEvent* jumped_to_ = nullptr;
  double t_s_ = 0, speed_ = 1;
  bool playing_ = false;
  mutable MissionModel model_;
  mutable double model_t_s_ = -1;  // time model_ was built for
};

}  // namespace nadir
