// ReplayTimeline: a recorded mission on a timeline. Rebuilds the MissionModel
// the operator saw at any mission time from the archive alone (the same
// model the live console draws), for replay, export and resume after a crash.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "db/archived_mission.h"
#include "mission/mission_model.h"

namespace nadir {

// One stretch of the mission spent in one state (the timeline's bands).
struct StateBand {
  MissionState state = MissionState::Idle;
  double from_s = 0, to_s = 0;
};

class ReplayTimeline {
 public:
  // `mission` must be loaded with blobs (captures are decoded from them).
  explicit ReplayTimeline(ArchivedMission mission);
  ~ReplayTimeline();
  ReplayTimeline(ReplayTimeline&&) noexcept;
  ReplayTimeline& operator=(ReplayTimeline&&) noexcept;

  const ArchivedMission& mission() const { return mission_; }
  // Mission time covered by the records (as MissionSummary::duration_s).
  double duration_s() const { return duration_s_; }
  // Times of every event, in recording order (ticks on a timeline).
  std::vector<double> event_times() const;
  const std::vector<StateBand>& state_bands() const { return bands_; }

  // What the operator saw at mission time t_s (clamped to [0, duration_s]):
  // state, alarms, captures with their analyses, cable comparison, site,
  // vehicle pose (of the latest capture), track samples and log up to t_s.
  // Captures are decoded and re-analysed once, on first use, and cached, so
  // scrubbing is cheap. Not thread-safe (the cache): one timeline per thread.
  MissionModel model_at(double t_s) const;

  // Where the archive and its replay disagree or a record cannot be decoded
  // ("capture 2 (seq 41): re-analysis finds 1 cable, the archive 2"). Filled
  // as captures are decoded; decode_all() decodes every capture first.
  const std::vector<std::string>& discrepancies() const;
  void decode_all() const;

 private:
  struct Cache;
  std::shared_ptr<const CaptureOutcome> decoded_capture(std::size_t index) const;

  ArchivedMission mission_;
  double duration_s_ = 0;
  std::vector<StateBand> bands_;
  // Per capture record: mission time at which the operator first saw it
  // (negative: never shown, e.g. the recorder died before the next event).
  std::vector<double> capture_shown_s_;
  std::vector<int> capture_analysis_;  // its analysis record, -1 when none
  std::unique_ptr<Cache> cache_;
};

}  // namespace nadir
