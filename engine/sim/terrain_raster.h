// Terrain visibility for a band of image rows by projecting the height
// field's cells into the image: each pixel's ray is tested exactly (ray /
// bilinear patch, the algebra of Terrain::intersect) against only the cells
// whose projected corners surround the pixel, instead of marching the ray
// through the grid. A bilinear patch lies inside the convex hull of its four
// corners, so the box around their projections holds every pixel that can
// see the cell: the result is the ray march's, to rounding.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/sim/frames.h"
#include "engine/sim/pinhole.h"
#include "engine/sim/terrain.h"

namespace nadir::sim {

// The unit rays of a band of image rows (structure of arrays, row-major,
// rows * cols entries), all from one camera centre.
struct RayBand {
  int row0 = 0, rows = 0, cols = 0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::vector<double> dx, dy, dz;
  std::vector<double> col_x;  // scratch: camera-frame x per column
  // Fills the rays of rows [row0, row0 + rows) as the reference ray caster
  // computes them (to rounding).
  void fill(const Pinhole& camera, const CameraPose& pose, int first_row, int row_count);
  int size() const { return rows * cols; }
};

// Scratch memory of terrain_hits, reused from band to band.
struct TerrainRasterScratch {
  struct Span {  // cell columns [j0, j1]; empty when j1 < j0
    int j0 = 0, j1 = -1;
    bool empty() const { return j1 < j0; }
  };
  struct Footprint {  // per cell row i0.., the columns a band can see
    int i0 = 0;
    std::vector<Span> rows;
  };
  std::vector<double> t_lo, t_hi, inv_dx, inv_dy;
  std::vector<double> u_prev, v_prev, u_cur, v_cur;
  Footprint footprint, narrow;
};

// t[p] = distance to the first terrain hit of ray p within t_max (the grid,
// or the ground plane Z = 0 beyond it), +inf when none: what
// Terrain::intersect returns. Falls back to Terrain::intersect per pixel when
// the camera is not above the terrain looking down (cells behind it).
void terrain_hits(const Terrain& terrain, const Pinhole& camera, const CameraPose& pose,
                  const RayBand& rays, double t_max, TerrainRasterScratch& scratch, double* t);

}  // namespace nadir::sim
