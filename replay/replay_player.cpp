// Playback state over a ReplayTimeline; the model is rebuilt only when the
// time moves, from the timeline's nearest snapshot.
#include "replay/replay_player.h"

#include <algorithm>

namespace nadir {

ReplayPlayer::ReplayPlayer(ReplayTimeline timeline) : timeline_(std::move(timeline)) {
  for (const MissionEvent& e : timeline_.mission().events)
    if (is_logged(e.what)) logged_.push_back(&e);
}

void ReplayPlayer::set_time(double t_s) {
  t_s_ = std::clamp(t_s, 0.0, duration_s());
  jumped_to_ = nullptr;
}

void ReplayPlayer::set_speed(double speed) { speed_ = std::clamp(speed, 0.25, 16.0); }

void ReplayPlayer::advance(double wall_dt_s) {
  if (!playing_) return;
  const MissionEvent* keep = jumped_to_;
  set_time(t_s_ + std::max(0.0, wall_dt_s) * speed_);
  if (wall_dt_s <= 0) jumped_to_ = keep;
  if (t_s_ >= duration_s()) playing_ = false;
}

void ReplayPlayer::jump_to(const MissionEvent* event) {
  set_time(event->t_s);
  jumped_to_ = event;
}

void ReplayPlayer::next_event() {
  const auto it = std::find_if(logged_.begin(), logged_.end(),
                               [this](const MissionEvent* e) { return e->t_s > t_s_ + 1e-9; });
  if (it != logged_.end()) jump_to(*it);
}

void ReplayPlayer::previous_event() {
  const auto it = std::find_if(logged_.rbegin(), logged_.rend(),
                               [this](const MissionEvent* e) { return e->t_s < t_s_ - 1e-9; });
  if (it != logged_.rend()) jump_to(*it);
}

const MissionModel& ReplayPlayer::model() const {
  if (model_t_s_ != t_s_) {
    model_ = timeline_.model_at(t_s_);
    model_t_s_ = t_s_;
  }
  return model_;
}

}  // namespace nadir
