// ReconnectingSource: a FrameSource that reopens its camera after it is lost
// (unplugged, crashed driver), with exponential backoff between attempts.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "engine/tracking/frame_source.h"

namespace nadir {

struct BackoffParams {
  double initial_s = 0.5;  // first wait after a loss or a failed attempt
  double factor = 2.0;     // each further failure multiplies the wait
  double max_s = 8.0;
};

class ReconnectingSource : public FrameSource {
 public:
  using Factory = std::function<Expected<std::unique_ptr<FrameSource>>()>;
  using Clock = std::function<double()>;      // monotonic seconds
  using Sleep = std::function<void(double)>;  // waits that many seconds

  // Clock and sleep default to std::chrono::steady_clock and
  // std::this_thread::sleep_for; tests pass a simulated pair.
  ReconnectingSource(std::string name, Factory open, BackoffParams backoff = {}, Clock clock = {},
                     Sleep sleep = {});

  // Opens on first use. While disconnected, waits for the next attempt if
  // it falls within timeout_s, else returns at once with
  // "NAME: camera lost: <cause>; next attempt in X s". Sequence numbers stay
  // increasing across reconnections.
  Expected<Frame> next_frame(double timeout_s) override;
  bool alive() const override { return true; }
  std::string name() const override { return name_; }

  bool connected() const { return source_ != nullptr; }
  int reconnections() const { return reconnections_; }
  double current_backoff_s() const { return backoff_s_; }

 private:
  std::string name_;
  Factory open_;
  BackoffParams params_;
  Clock clock_;
  Sleep sleep_;
  std::unique_ptr<FrameSource> source_;
  bool ever_connected_ = false;
  int reconnections_ = 0;
  double backoff_s_;
  double next_attempt_s_ = -1e300;
  std::string last_error_;
  std::uint64_t sequence_base_ = 0, next_sequence_ = 0;
};

}  // namespace nadir
