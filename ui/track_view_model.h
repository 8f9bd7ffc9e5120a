// What the tracking panel plots, from the mission's track samples: recent
// offsets, the detection rate and the latest centering command.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mission/mission_model.h"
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

// Time of the newest sample with the tag detected (nullopt: never detected).
std::optional<double> last_fix_t_s(const std::vector<TrackSampleRecord>& track);

// The tracking panel's numbers as text: never zeros for what is not known
// ("--" without a fix), and how old the last fix is.
struct TrackReadout {
  bool fix = false;  // the newest sample saw the tag and the robot is not lost
  bool lost = false;
  std::string status;   // "Tag detected", "Tag not detected", "ROBOT LOST"
  std::string fix_age;  // "fix 0.1 s old", "last fix 3.2 s ago (at 00:41)", "no fix yet"
  std::string range, offset_camera, offset_level;  // "Range 2.31 m" or "Range --"
};
TrackReadout track_readout(const MissionModel& model);

// The robot's path over the terrain grid: the cells of the detected samples,
// oldest first, a cell repeated only when the robot left it and came back.
struct GridCell {
  int row = -1, col = -1;
  bool operator==(const GridCell&) const = default;
};
std::vector<GridCell> robot_path(const std::vector<TrackSampleRecord>& track);

// The robot's course over the ground in grid terms (degrees clockwise from
// "up" the grid, rows growing down), from its last `cells` distinct cells;
// nullopt while it has not moved.
std::optional<double> course_on_grid_deg(const std::vector<GridCell>& path, int cells = 4);

// The robot's heading (from its tag) in the same grid terms: the last fix's
// compass heading less the yaw of the capture the grid belongs to; nullopt
// without a fix or a heading (archives before schema 4).
std::optional<double> heading_on_grid_deg(const MissionModel& m);

}  // namespace nadir::ui
