// The reducer over a recorded mission, from the nearest snapshot.
#include "replay/replay_timeline.h"

#include <algorithm>

#include "mission/mission_reducer.h"

namespace nadir {

ReplayTimeline::ReplayTimeline(RecordedMission mission, std::size_t snapshot_every)
    : mission_(std::move(mission)), snapshot_every_(std::max<std::size_t>(1, snapshot_every)) {
  MissionModel m;
  StateBand band{MissionState::Idle, 0, 0};
  for (std::size_t i = 0; i < mission_.events.size(); ++i) {
    if (i % snapshot_every_ == 0) snapshots_.push_back(m);
    const MissionEvent& e = mission_.events[i];
    apply(m, e);
    duration_s_ = std::max(duration_s_, e.t_s);
    if (const auto* s = std::get_if<ev::StateChanged>(&e.what); s && s->to != band.state) {
      band.to_s = e.t_s;
      bands_.push_back(band);  // also when empty: every state visited is a band
      band = {s->to, e.t_s, 0};
    }
  }
  if (snapshots_.empty()) snapshots_.push_back(m);
  band.to_s = std::max(duration_s_, band.from_s);
  bands_.push_back(band);
}

std::vector<double> ReplayTimeline::event_times() const {
  std::vector<double> times;
  for (const MissionEvent& e : mission_.events)
    if (is_logged(e.what)) times.push_back(e.t_s);
  return times;
}

MissionModel ReplayTimeline::model_after(std::size_t count) const {
  count = std::min(count, mission_.events.size());
  const std::size_t k = std::min(count / snapshot_every_, snapshots_.size() - 1);
  MissionModel m = snapshots_[k];
  for (std::size_t i = k * snapshot_every_; i < count; ++i) apply(m, mission_.events[i]);
  return m;
}

std::size_t ReplayTimeline::events_until(double t_s) const {
  // Events are in recording order, so their times never decrease.
  const auto it = std::upper_bound(mission_.events.begin(), mission_.events.end(), t_s,
                                   [](double t, const MissionEvent& e) { return t < e.t_s; });
  return std::size_t(it - mission_.events.begin());
}

MissionModel ReplayTimeline::model_at(double t_s) const {
  const double t = std::clamp(t_s, 0.0, duration_s_);
  MissionModel m = model_after(events_until(t));
  m.t_s = t;
  return m;
}

}  // namespace nadir
