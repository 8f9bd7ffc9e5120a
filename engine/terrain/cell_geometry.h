// Internal helpers of the terrain module: where a pixel's ray meets a cell's
// plane, and plane heights. Not part of the public API.
#pragma once

#include <array>

#include "engine/terrain/plane_grid.h"

namespace nadir::terrain_detail {

inline double plane_z_m(const CellPlane& p, double x_m, double y_m) {
  return p.a * x_m + p.b * y_m + p.c;
}

// Ground point (x, y, z) of pixel (row_px, col_px) on the plane of `cell`.
// With a camera model: the ray intersected with the plane, or, when the ray
// misses it (plane almost along the ray, or behind the camera), the ray at the
// cell's mean depth. Without one: the cell's centroid. `cell` must be valid.
std::array<double, 3> pixel_on_plane(const PlaneGrid& grid, const CellPlane& cell, double row_px,
                                     double col_px);

}  // namespace nadir::terrain_detail
