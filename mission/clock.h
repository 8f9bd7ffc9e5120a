// Clock: where the mission gets its time, so tests step time by hand and a
// whole mission runs in milliseconds of wall time.
#pragma once

#include <chrono>
#include <string>

namespace nadir {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual double now_s() const = 0;  // monotonic seconds
};

class SteadyClock : public Clock {
 public:
  double now_s() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

class ManualClock : public Clock {
 public:
  double now_s() const override { return now_s_; }
  void advance(double dt_s) { now_s_ += dt_s; }

 private:
  double now_s_ = 0;
};

// The current wall time as ISO 8601 UTC with milliseconds, for records.
std::string wall_time_utc_now();

}  // namespace nadir
