// PointCloud: an organised stereo point cloud (points indexed by the pixel of
// the reference image they came from) plus that reference image.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/common/huge_page_allocator.h"

namespace nadir {

// One matched pixel. Camera frame: x right, y down, z along the optical axis
// (= distance from the camera), all in metres. 24 bytes, so a full 640x480
// cloud takes about 7 MB.
struct CloudPoint {
  float x_m = 0;
  float y_m = 0;
  float z_m = 0;
  float disparity_px = 0;
  std::uint16_t row = 0;  // pixel row i in the reference image
  std::uint16_t col = 0;  // pixel column j in the reference image
  std::uint8_t r = 0, g = 0, b = 0;
};

// An image's bytes, in huge pages too: a 640x480 image is 225 fresh 4 KiB
// pages, about 3 ms of faults here, against one 2 MiB page.
using ImageBytes = HugeVector<std::uint8_t>;

// The reference (left) camera image, 8-bit RGB, row-major, 3 bytes a pixel.
struct RgbImage {
  int width = 0;
  int height = 0;
  ImageBytes rgb;

  bool empty() const { return width <= 0 || height <= 0; }
};

// A cloud's points: 7 MB for a full 640x480 cloud, filled right after
// allocation, so in huge pages.
using CloudPoints = HugeVector<CloudPoint>;

// Points are stored sparsely (holes = pixels without a point) in the order
// they were produced or read, which keeps file round-trips exact. Every
// point's row/col lies inside width x height, and no pixel has two points:
// readers and the stereo pipeline guarantee it.
struct PointCloud {
  int width = 0;  // pixels of the reference image
  int height = 0;
  std::string time;  // capture timestamp as written in the file (#time=)
  CloudPoints points;
  RgbImage image;  // may be empty when the source had no image

  // Fraction of pixels that have a point, in [0, 1].
  double density() const {
    const double pixels = double(width) * double(height);
    return pixels > 0 ? double(points.size()) / pixels : 0.0;
  }
};

}  // namespace nadir
