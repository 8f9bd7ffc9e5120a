// The stereo points of the detected cables themselves, so that the ground's
// planes are fitted without them: a cable crossing a cell pulls its plane
// tens of degrees off the ground, and the neighbour-angle test then rejects
// the flat cells on both sides of it.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/cables/cable_detector.h"
#include "engine/cloud/point_cloud.h"
#include "engine/terrain/plane_grid.h"

namespace nadir {

// One flag per cloud point: 1 where the point lies within the widest
// expected cable (max_cable_width_m, in pixels at the cable's depth) of a
// detected cable's edge pixels and stands at least min_height_m nearer the
// camera than the farthest point that close (the ground beside the cable).
// Only points near detected cables are ever flagged: an obstacle's top is
// ground to the planes, however high.
std::vector<std::uint8_t> cable_point_flags(const PointCloud& cloud, const PlaneGrid& grid,
                                            const std::vector<Cable>& cables,
                                            double max_cable_width_m, double min_height_m = 0.05);
// The same into `flags`, whose memory is reused (AnalysisWorkspace keeps it).
void cable_point_flags(const PointCloud& cloud, const PlaneGrid& grid,
                       const std::vector<Cable>& cables, double max_cable_width_m,
                       std::vector<std::uint8_t>& flags, double min_height_m = 0.05);

}  // namespace nadir
