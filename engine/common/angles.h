// Angle helpers shared by the mission and the views.
#pragma once

#include <cmath>

namespace nadir {

// A heading or heading difference in (-180, 180] degrees.
inline double wrap_heading_deg(double a) {
  a = std::fmod(a, 360.0);
  if (a > 180) a -= 360;
  if (a <= -180) a += 360;
  return a;
}

}  // namespace nadir
