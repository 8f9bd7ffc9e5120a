// Ideal pinhole intrinsics from a horizontal field of view.
#include "engine/sim/pinhole.h"

#include <cmath>

namespace nadir::sim {

Pinhole pinhole_from_hfov(int width_px, int height_px, double hfov_deg) {
  Pinhole p;
  p.width_px = width_px;
  p.height_px = height_px;
  p.f_px = 0.5 * width_px / std::tan(0.5 * hfov_deg * M_PI / 180.0);
  p.cx_px = 0.5 * (width_px - 1);
  p.cy_px = 0.5 * (height_px - 1);
  return p;
}

}  // namespace nadir::sim
