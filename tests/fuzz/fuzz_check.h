// What every fuzzed reader must guarantee for an accepted input: the cloud
// keeps PointCloud's invariants and survives a write/read round trip.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "engine/cloud/format_support.h"
#include "engine/cloud/point_cloud.h"

namespace nadir::fuzz {

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

inline void check_invariants(const PointCloud& c) {
  if (c.width < 0 || c.height < 0) fail("negative size");
  if (cloud_io::find_pixel_problem(c)) fail("point outside the image or two on one pixel");
  if (c.points.size() > std::size_t(c.width) * std::size_t(c.height))
    fail("more points than pixels");
  if (!c.image.empty() && (c.image.width != c.width || c.image.height != c.height ||
                           c.image.rgb.size() != std::size_t(c.width) * std::size_t(c.height) * 3))
    fail("image does not match the cloud");
}

// A few hundred bytes of PLY may legally describe a 100-million-pixel image
// (size comment or large i/j); rebuilding it three times under ASan takes
// seconds and finds nothing new, so such clouds skip the round trips.
inline bool too_large_to_round_trip(const PointCloud& c) {
  return std::size_t(c.width) * std::size_t(c.height) > 4'000'000;
}

inline void check_same(const PointCloud& a, const PointCloud& b) {
  if (a.width != b.width || a.height != b.height) fail("round trip changed the size");
  if (a.points.size() != b.points.size()) fail("round trip changed the point count");
  for (std::size_t k = 0; k < a.points.size(); ++k) {
    const CloudPoint &p = a.points[k], &q = b.points[k];
    if (std::memcmp(&p.x_m, &q.x_m, 4) || std::memcmp(&p.y_m, &q.y_m, 4) ||
        std::memcmp(&p.z_m, &q.z_m, 4) || std::memcmp(&p.disparity_px, &q.disparity_px, 4) ||
        p.row != q.row || p.col != q.col || p.r != q.r || p.g != q.g || p.b != q.b)
      fail("round trip changed a point");
  }
}

}  // namespace nadir::fuzz
