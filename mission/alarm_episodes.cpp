// Episodes of unsafe moves, with the hysteresis that ends them.
#include "mission/alarm_episodes.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "mission/robot_hazard.h"

namespace nadir {
namespace {

// The heading comes from the robot's own motion: the newest fix against the
// latest one at least this far behind it (closer than that, the UAV's sway
// and the detector's noise would make up a direction)...
constexpr double kHeadingBaselineM = 0.10;
// ...among the fixes of this long ago at most (older: the robot stopped).
constexpr double kHeadingWindowS = 3.0;

}  // namespace

void UnsafeMoveEpisodes::reset() {
  in_episode_ = false;
  safe_since_s_ = -1;
  fixes_.clear();
}

std::optional<double> UnsafeMoveEpisodes::heading_deg() const {
  if (fixes_.size() < 2) return std::nullopt;
  const Fix& now = fixes_.back();
  for (auto it = fixes_.rbegin() + 1; it != fixes_.rend(); ++it) {
    const double de = now.east_m - it->east_m, dn = now.north_m - it->north_m;
    if (std::hypot(de, dn) >= kHeadingBaselineM) return std::atan2(de, dn) * 180 / std::numbers::pi;
  }
  return std::nullopt;
}

EpisodeStep UnsafeMoveEpisodes::observe(const MissionModel& m) {
  const CaptureOutcome* capture = m.site_capture();
  if (m.track.empty() || !capture) return {};
  const TrackSampleRecord& s = m.track.back();
  if (!s.detected) return {};
  fixes_.push_back({s.t_s, m.vehicle.pose.east_m + s.east_m, m.vehicle.pose.north_m + s.north_m});
  while (!fixes_.empty() && fixes_.front().t_s < s.t_s - kHeadingWindowS) fixes_.pop_front();

  const std::string hazard = robot_hazard_text(*capture, s.cell_row, s.cell_col, heading_deg());
  if (!hazard.empty()) {
    safe_since_s_ = -1;
    if (in_episode_) return {};
    in_episode_ = true;
    return {EpisodeStep::Kind::Raise, hazard};
  }
  if (!in_episode_) return {};
  if (safe_since_s_ < 0) safe_since_s_ = s.t_s;
  if (s.t_s - safe_since_s_ < clear_after_s_) return {};
  in_episode_ = false;
  char text[96];
  std::snprintf(text, sizeof text, "Robot back on safe ground (every move safe for %.1f s)",
                s.t_s - safe_since_s_);
  safe_since_s_ = -1;
  return {EpisodeStep::Kind::Clear, text};
}

}  // namespace nadir
