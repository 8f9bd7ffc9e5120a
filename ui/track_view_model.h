// What the tracking panel plots, from the mission's track samples: recent
// offsets, the detection rate and the latest centering command.
#pragma once

#include <vector>

#include "mission/mission_records.h"

namespace nadir::ui {

struct OffsetSeries {
  std::vector<float> north_m, east_m, range_m;  // detected samples only, oldest first
};

// The detected samples of the last `window_s` seconds before the newest one.
OffsetSeries recent_offsets(const std::vector<TrackSampleRecord>& track, double window_s);

// Fraction of samples in the last `window_s` seconds with the tag detected
// (0 when there are none).
double detection_rate(const std::vector<TrackSampleRecord>& track, double window_s);

// Samples per second over the last `window_s` seconds.
double sample_rate_hz(const std::vector<TrackSampleRecord>& track, double window_s);

}  // namespace nadir::ui
