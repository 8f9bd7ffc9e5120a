// Link quality from what arrives: message rate over a short window, and
// loss from gaps in each sender's sequence numbers (MAVLink senders number
// every frame, 0..255, per system and component).
#pragma once

#include <cstdint>
#include <deque>
#include <map>

namespace nadir::mavlink {

class LinkQualityMeter {
 public:
  // One frame from (sysid, compid) with sequence number `seq`, at now_s.
  void on_frame(std::uint8_t sysid, std::uint8_t compid, std::uint8_t seq, double now_s);
  // After a silence the gap in the sequence says nothing (it wraps at 256).
  void forget_sequences() { last_seq_.clear(); }

  double rate_hz(double now_s) const;       // frames per second, last 2 s
  double loss_percent(double now_s) const;  // missing frames, last 5 s
  std::uint64_t received() const { return received_; }
  std::uint64_t lost() const { return lost_; }

 private:
  static constexpr double kRateWindowS = 2.0;
  static constexpr double kLossWindowS = 5.0;
  struct Arrival {
    double t_s;
    int missing_before;  // frames missing just before this one
  };
  void expire(double now_s) const;

  std::map<std::uint16_t, std::uint8_t> last_seq_;
  mutable std::deque<Arrival> recent_;
  std::uint64_t received_ = 0, lost_ = 0;
};

}  // namespace nadir::mavlink
