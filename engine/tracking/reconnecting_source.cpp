// ReconnectingSource: drop the source when it reports itself dead, retry the
// factory on an exponential schedule, keep sequence numbers monotonic.
#include "engine/tracking/reconnecting_source.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

namespace nadir {
namespace {

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

}  // namespace

ReconnectingSource::ReconnectingSource(std::string name, Factory open, BackoffParams backoff,
                                       Clock clock, Sleep sleep)
    : name_(std::move(name)),
      open_(std::move(open)),
      params_(backoff),
      clock_(std::move(clock)),
      sleep_(std::move(sleep)),
      backoff_s_(backoff.initial_s) {
  if (!clock_)
    clock_ = [] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
          .count();
    };
  if (!sleep_)
    sleep_ = [](double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); };
}

Expected<Frame> ReconnectingSource::next_frame(double timeout_s) {
  if (!source_) {
    double now = clock_();
    const double wait = next_attempt_s_ - now;
    if (wait > timeout_s)
      return Error{name_ + ": camera lost: " + last_error_ + "; next attempt in " + seconds(wait)};
    if (wait > 0) {
      sleep_(wait);
      now = clock_();
    }
    auto opened = open_();
    if (!opened) {
      last_error_ = opened.error().message;
      next_attempt_s_ = now + backoff_s_;
      const double waited = backoff_s_;
      backoff_s_ = std::min(params_.max_s, backoff_s_ * params_.factor);
      return Error{name_ + ": camera lost: " + last_error_ + "; next attempt in " +
                   seconds(waited)};
    }
    source_ = std::move(opened).value();
    if (ever_connected_) ++reconnections_;
    ever_connected_ = true;
    backoff_s_ = params_.initial_s;
    sequence_base_ = next_sequence_;
  }
  auto frame = source_->next_frame(timeout_s);
  if (!frame) {
    if (!source_->alive()) {
      last_error_ = frame.error().message;
      source_.reset();
      next_attempt_s_ = clock_() + backoff_s_;
      return Error{name_ + ": camera lost: " + last_error_ + "; reconnecting in " +
                   seconds(backoff_s_)};
    }
    return frame;  // a timeout or a damaged frame: the camera is still there
  }
  frame->sequence += sequence_base_;
  next_sequence_ = std::max(next_sequence_, frame->sequence + 1);
  return frame;
}

}  // namespace nadir
