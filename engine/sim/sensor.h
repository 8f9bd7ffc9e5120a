// The simulated cameras' sensor: linear radiance (RGB, float) to 8-bit BGR
// with approximately Gaussian noise drawn from a hash of the pixel, so a pixel
// comes out the same whichever order, band or thread computes it.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

namespace nadir::sim {

struct SensorNoise {
  double sigma_dn = 0;  // 0 or noise off: exact rounding
  bool enabled = true;
  std::uint32_t seed = 0;
};

// One image row: `row` is its index in the whole image of `cols` columns
// (it picks the noise), `radiance` and `out` hold cols pixels.
void radiance_row_to_bgr8(const cv::Vec3f* radiance, int row, int cols, const SensorNoise& noise,
                          cv::Vec3b* out);

// A whole CV_32FC3 radiance image to CV_8UC3 BGR.
cv::Mat radiance_to_bgr8(const cv::Mat& radiance, const SensorNoise& noise);

}  // namespace nadir::sim
