// Windows over the track samples (they arrive in time order).
#include "ui/track_view_model.h"

namespace nadir::ui {
namespace {

// Index of the first sample within window_s of the newest.
std::size_t window_begin(const std::vector<TrackSampleRecord>& track, double window_s) {
  if (track.empty()) return 0;
  const double from = track.back().t_s - window_s;
  std::size_t i = track.size();
  while (i > 0 && track[i - 1].t_s >= from) --i;
  return i;
}

}  // namespace

OffsetSeries recent_offsets(const std::vector<TrackSampleRecord>& track, double window_s) {
  OffsetSeries s;
  for (std::size_t i = window_begin(track, window_s); i < track.size(); ++i) {
    if (!track[i].detected) continue;
    s.north_m.push_back(float(track[i].north_m));
    s.east_m.push_back(float(track[i].east_m));
    s.range_m.push_back(float(track[i].range_m));
  }
  return s;
}

double detection_rate(const std::vector<TrackSampleRecord>& track, double window_s) {
  const std::size_t begin = window_begin(track, window_s);
  if (begin >= track.size()) return 0;
  int detected = 0;
  for (std::size_t i = begin; i < track.size(); ++i) detected += track[i].detected ? 1 : 0;
  return double(detected) / double(track.size() - begin);
}

double sample_rate_hz(const std::vector<TrackSampleRecord>& track, double window_s) {
  const std::size_t begin = window_begin(track, window_s);
  if (track.size() - begin < 2) return 0;
  const double span = track.back().t_s - track[begin].t_s;
  return span > 0 ? double(track.size() - begin - 1) / span : 0;
}

}  // namespace nadir::ui
