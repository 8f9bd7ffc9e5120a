// Where the tracked robot is on the terrain grid of the site's analysis, the
// moves that are unsafe from there, and how a yaw change turns the image.
#pragma once

#include <string>

#include "mission/mission_model.h"

namespace nadir {

// A capture's reference camera on the ground: its position (east, north, m)
// and its image axes (camera x = the vehicle's right, camera y = its tail)
// as east/north unit vectors. Assumes a level capture looking straight down.
struct CaptureGroundFrame {
  double cam_e, cam_n, right_e, right_n, fwd_e, fwd_n;
};
CaptureGroundFrame capture_ground_frame(const CaptureOutcome& capture);

struct RobotCell {
  int row = -1, col = -1;           // -1: outside the analysed area
  double cam_x_m = 0, cam_y_m = 0;  // robot in the capture's camera frame
};

// The robot at (north_m, east_m) from the UAV now, in the grid of `capture`
// (taken from another pose). Assumes a level capture; the stereo rig looks
// straight down with image up = the vehicle's nose.
RobotCell locate_robot_cell(const CaptureOutcome& capture, const VehiclePoseRecord& uav_now,
                            double north_m, double east_m);

// World position of a cell's centre seen in `capture`:
// where the UAV must hover to lower the robot onto it.
struct WorldPoint {
  double east_m = 0, north_m = 0;
};
WorldPoint cell_world_position(const CaptureOutcome& capture, int row, int col);

// "" when every move from the cell is safe; otherwise one sentence naming
// each unsafe direction and why (drop-off, unacceptable terrain, edge).
std::string unsafe_moves_text(const SiteAnalysis& analysis, int row, int col);

// The change of every line's orientation in the nadir image when the UAV
// yaws by yaw_change_deg (clockwise seen from above): -yaw_change_deg, in
// (-90, 90]. The cross-view cable comparison uses the measured value.
double image_rotation_from_yaw_change_deg(double yaw_change_deg);

}  // namespace nadir
