// Playback state over a ReplayTimeline; the model is rebuilt only when the
// time moves (the timeline caches decoded captures, so this is cheap).
#include "db/replay_player.h"

#include <algorithm>

namespace nadir {

ReplayPlayer::ReplayPlayer(ReplayTimeline timeline)
    : timeline_(std::move(timeline)), event_times_(timeline_.event_times()) {
  std::sort(event_times_.begin(), event_times_.end());
}

void ReplayPlayer::set_time(double t_s) { t_s_ = std::clamp(t_s, 0.0, duration_s()); }

void ReplayPlayer::set_speed(double speed) { speed_ = std::clamp(speed, 0.25, 16.0); }

void ReplayPlayer::advance(double wall_dt_s) {
  if (!playing_) return;
  set_time(t_s_ + std::max(0.0, wall_dt_s) * speed_);
  if (t_s_ >= duration_s()) playing_ = false;
}

void ReplayPlayer::next_event() {
  const auto it = std::upper_bound(event_times_.begin(), event_times_.end(), t_s_ + 1e-9);
  if (it != event_times_.end()) set_time(*it);
}

void ReplayPlayer::previous_event() {
  const auto it = std::lower_bound(event_times_.begin(), event_times_.end(), t_s_ - 1e-9);
  if (it != event_times_.begin()) set_time(*std::prev(it));
}

const MissionModel& ReplayPlayer::model() const {
  if (model_t_s_ != t_s_) {
    model_ = timeline_.model_at(t_s_);
    model_t_s_ = t_s_;
  }
  return model_;
}

}  // namespace nadir
