// Windowed rate and loss.
#include "mission/mavlink/link_quality_meter.h"

#include <algorithm>

namespace nadir::mavlink {

void LinkQualityMeter::on_frame(std::uint8_t sysid, std::uint8_t compid, std::uint8_t seq,
                                double now_s) {
  const std::uint16_t source = std::uint16_t(sysid << 8 | compid);
  int missing = 0;
  if (auto it = last_seq_.find(source); it != last_seq_.end()) {
    const int step = std::uint8_t(seq - it->second);
    if (step == 0) return;  // a duplicate: not a new frame
    missing = step - 1;
  }
  last_seq_[source] = seq;
  ++received_;
  lost_ += std::uint64_t(missing);
  recent_.push_back({now_s, missing});
  expire(now_s);
}

void LinkQualityMeter::expire(double now_s) const {
  while (!recent_.empty() && recent_.front().t_s < now_s - kLossWindowS) recent_.pop_front();
}

double LinkQualityMeter::rate_hz(double now_s) const {
  expire(now_s);
  const auto n = std::count_if(recent_.begin(), recent_.end(),
                               [&](const Arrival& a) { return a.t_s >= now_s - kRateWindowS; });
  return double(n) / kRateWindowS;
}

double LinkQualityMeter::loss_percent(double now_s) const {
  expire(now_s);
  double missing = 0;
  for (const Arrival& a : recent_) missing += a.missing_before;
  const double total = missing + double(recent_.size());
  return total > 0 ? 100.0 * missing / total : 0.0;
}

}  // namespace nadir::mavlink
