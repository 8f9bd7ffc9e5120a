// MemoryMissionStore: a MissionStore that keeps everything in memory, for
// tests and for runs without an archive. Every record is "durable" at once.
#pragma once

#include <mutex>

#include "mission/mission_store.h"

namespace nadir {

class MemoryMissionStore : public MissionStore {
 public:
  struct Mission {
    MissionInfo info;
    std::string outcome, ended_utc;
    std::vector<EventRecord> events;
    std::vector<CaptureRecord> captures;
    std::vector<AnalysisRecord> analyses;
    std::vector<TrackSampleRecord> track;
    std::vector<TelemetryRecord> telemetry;
    std::vector<FrameRecord> frames;
  };

  Expected<std::int64_t> begin_mission(const MissionInfo& info) override {
    std::lock_guard lock(mutex_);
    missions_.push_back({info, "", "", {}, {}, {}, {}, {}, {}});
    return std::int64_t(missions_.size());
  }
  Status end_mission(std::int64_t id, const std::string& outcome,
                     const std::string& wall_time_utc) override {
    std::lock_guard lock(mutex_);
    if (id < 1 || id > std::int64_t(missions_.size())) return Error{"no such mission"};
    missions_[std::size_t(id - 1)].outcome = outcome;
    missions_[std::size_t(id - 1)].ended_utc = wall_time_utc;
    return Ok{};
  }
  std::uint64_t record_event(std::int64_t id, const EventRecord& e) override {
    return add(id, &Mission::events, e);
  }
  std::uint64_t record_capture(std::int64_t id, const CaptureRecord& c) override {
    return add(id, &Mission::captures, c);
  }
  std::uint64_t record_analysis(std::int64_t id, const AnalysisRecord& a) override {
    return add(id, &Mission::analyses, a);
  }
  std::uint64_t record_track_sample(std::int64_t id, const TrackSampleRecord& s) override {
    return add(id, &Mission::track, s);
  }
  std::uint64_t record_telemetry(std::int64_t id, const TelemetryRecord& t) override {
    return add(id, &Mission::telemetry, t);
  }
  std::uint64_t record_frame(std::int64_t id, const FrameRecord& f) override {
    return add(id, &Mission::frames, f);
  }
  std::uint64_t durable_sequence() const override {
    std::lock_guard lock(mutex_);
    return sequence_;
  }
  Status flush() override { return Ok{}; }
  std::string last_error() const override {
    std::lock_guard lock(mutex_);
    return failure_;
  }
  double write_failing_s() const override {
    std::lock_guard lock(mutex_);
    return failing_s_;
  }
  // Tests: writes "fail" with `error` for `failing_s` (empty: they succeed).
  void set_failure(std::string error, double failing_s) {
    std::lock_guard lock(mutex_);
    failure_ = std::move(error);
    failing_s_ = failure_.empty() ? 0.0 : failing_s;
  }

  const Mission& mission(std::int64_t id) const { return missions_.at(std::size_t(id - 1)); }

 private:
  template <typename T>
  std::uint64_t add(std::int64_t id, std::vector<T> Mission::*list, const T& record) {
    std::lock_guard lock(mutex_);
    (missions_.at(std::size_t(id - 1)).*list).push_back(record);
    return ++sequence_;
  }

  mutable std::mutex mutex_;
  std::vector<Mission> missions_;
  std::uint64_t sequence_ = 0;
  std::string failure_;
  double failing_s_ = 0;
};

}  // namespace nadir
