// ReplayPlayer: a recorded mission played back on its timeline. It is a
// MissionControl like the live Mission, so the console draws replay with the
// same views; every operator command is refused (read-only).
#pragma once

#include <cstdint>
#include <string>

#include "db/replay_timeline.h"
#include "mission/mission_control.h"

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
  // when there is none).
  void next_event();
  void previous_event();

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
  const AnalysisParams& analysis_params() const override { return params_; }
  bool set_analysis_params(const AnalysisParams&) override { return false; }
  std::string operator_name() const override { return timeline_.mission().info.operator_name; }
  bool set_operator_name(const std::string&) override { return false; }

 private:
  ReplayTimeline timeline_;
  AnalysisParams params_;  // the defaults: each analysis keeps its own record
  std::vector<double> event_times_;
  double t_s_ = 0, speed_ = 1;
  bool playing_ = false;
  mutable MissionModel model_;
  mutable double model_t_s_ = -1;  // time model_ was built for
};

}  // namespace nadir
