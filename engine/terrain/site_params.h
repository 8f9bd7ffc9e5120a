// SiteParams: what a deployment site must offer the robot — room for its
// footprint at any heading, level ground under it, and distance from cables.
#pragma once

#include <algorithm>
#include <cmath>

namespace nadir {

struct SiteParams {
  // The robot's footprint (the simulated robot's 0.50 x 0.40 m by default)
  // and the margin kept around it on every side.
  double robot_length_m = 0.50;
  double robot_width_m = 0.40;
  double margin_m = 0.05;
  // Roll/pitch amplitude of the hovering UAV: the robot touches down up to
  // height x tan(sway) from the point under the winch. 1 deg is the
  // simulated vehicle's sway; a gusty day needs more.
  double sway_deg = 1.0;
  // The ground a site is chosen on and its disc may cover: acceptable cells
  // of the largest traversable region, the most clearance first (true, the
  // thesis' order), or (false) any cell with a plane up to
  // max_cell_slope_deg, bounded by drop-offs and ground never seen, of which
  // stereo saw at least min_disc_coverage. Either way the plane fitted over
  // the whole disc then judges the ground under the robot.
  bool room_on_acceptable_cells = false;
  // Whether the disc must also lie within that ground, with no drop-off
  // between its cells (the distance to the region's border at least the
  // disc's radius). Off by default, by measurement (README, "Site
  // safety"): on mission_default 1-40 it left room almost nowhere (39 of 40
  // missions refused, the per-cell test rejecting 38 % of flat ground),
  // while the disc's own plane and steps below, fitted at the robot's
  // scale, cut the unsafe sites chosen from 18 to 3.
  bool require_room = false;
  double max_cell_slope_deg = 20;
  double min_disc_coverage = 0.75;
  // The ground under the footprint: the plane fitted to every point in the
  // footprint's disc may tilt this much, and the ground may stand this far
  // off it, measured on the median of each step_bin_m square of the disc
  // (GroundDiscFit::step_m: stereo noise does not veto a flat site, a step
  // as wide as a bin does). 10 deg and 0.04 m are the limits a touchdown is
  // judged by. Smaller bins see narrower steps and more noise.
  double max_tilt_deg = 10;
  double max_step_m = 0.04;
  double step_bin_m = 0.05;  // see GroundDiscFit::step_m
  // A disc with fewer points than this says nothing about the ground.
  int min_disc_points = 200;
  // The horizontal distance kept between the site centre and the vertical
  // projection of every elevated cable: the footprint's half diagonal
  // (0.32 m), its margin and the tether's sway with a few centimetres to
  // spare. Below it the site is refused, not cautioned.
  double cable_clearance_m = 0.5;

  // The thesis' rule, which archives made before the footprint was judged
  // were proposed by: the most clearance wins, with no room, ground or cable
  // distance required.
  static SiteParams clearance_only() {
    SiteParams p;
    p.robot_length_m = p.robot_width_m = p.margin_m = p.sway_deg = 0;
    p.max_tilt_deg = 90;
    p.max_step_m = 1e9;
    p.min_disc_points = 0;
    p.cable_clearance_m = 0;
    p.room_on_acceptable_cells = true;
    return p;
  }

  // Radius of the disc that covers the footprint with its margin at any
  // heading, grown by the touchdown scatter from height_m above the ground.
  double footprint_radius_m(double height_m) const {
    const double half_diagonal =
        0.5 * std::hypot(robot_length_m + 2 * margin_m, robot_width_m + 2 * margin_m);
    return half_diagonal + std::max(0.0, height_m) * std::tan(sway_deg * M_PI / 180);
  }
};

}  // namespace nadir
