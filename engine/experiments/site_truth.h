// Is a deployment site truly safe for the robot? The simulator's truth of the
// ground and cables around a site centre: the slope and step of the true
// terrain in the disc covering the robot's footprint at any heading, and the
// horizontal distance to the nearest elevated cable's vertical projection.
// This is the truth rule of issue 10, item 5: experiment-sites and the tests
// judge a site by it (never the mission itself).
#pragma once

#include <array>

#include "engine/sim/world.h"

namespace nadir {

struct SiteTruthRule {
  double disc_radius_m = 0.32;  // half the 0.50 x 0.40 m footprint's diagonal
  double max_slope_deg = 10;
  double max_step_m = 0.04;
  double min_cable_distance_m = 0.45;
  double sample_m = 0.01;  // spacing of the height samples inside the disc
};

// The rule for a robot of that length and width: disc radius = half the
// footprint's diagonal, the other limits as SiteTruthRule's defaults.
SiteTruthRule site_truth_rule_for_robot(double length_m, double width_m);
SiteTruthRule site_truth_rule_for_robot(const sim::World& world);

struct SiteTruth {
  // The least-squares plane z = a x + b y + c through the true heights
  // sampled every sample_m inside the disc: its tilt from level, and the
  // largest |residual| from it.
  double slope_deg = 0;
  double step_m = 0;
  // Horizontal distance from the centre to the nearest elevated cable's axis
  // projected onto the ground (x, y); infinity when there is none.
  double cable_distance_m = 0;
  bool safe = false;  // slope, step and cable distance all within the rule
};

// Truth at the site centred on world (x_m east, y_m north).
SiteTruth site_truth(const sim::World& world, double x_m, double y_m, const SiteTruthRule& rule);

// The terrain part alone (slope and step; cable_distance_m = infinity, safe
// judged on slope and step): a grid cell's own ground.
SiteTruth terrain_truth(const sim::World& world, double x_m, double y_m, const SiteTruthRule& rule);

// The terrain over a ground quadrilateral (world east/north corners in order
// around it; a grid cell's whole footprint, not only its inscribed disc):
// heights sampled about every rule.sample_m over it, bilinearly between the
// corners. cable_distance_m = infinity, safe judged on slope and step.
using GroundQuad = std::array<std::array<double, 2>, 4>;
SiteTruth quad_terrain_truth(const sim::World& world, const GroundQuad& corners_m,
                             const SiteTruthRule& rule);

// Horizontal distance from (x_m, y_m) to the nearest elevated cable's
// vertical projection; infinity when the world has none.
double horizontal_cable_distance_m(const sim::World& world, double x_m, double y_m);

}  // namespace nadir
