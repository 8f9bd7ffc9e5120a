// The sensor model (engine/sim/sensor.h): the row conversion, whose noise
// hashes are drawn in vectorised chunks, gives the per-pixel formula's
// values to the bit, for widths that are and are not a whole number of
// chunks, including radiance far outside [0, 1] and NaN (saturated).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "engine/sim/noise.h"
#include "engine/sim/sensor.h"

namespace nadir::sim {
namespace {

// The conversion as it was written per channel value.
cv::Vec3b reference_pixel(const cv::Vec3f& rgb, int row, int col, int cols, const SensorNoise& n) {
  cv::Vec3b out;
  const float sigma = float(n.sigma_dn);
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t px = std::uint32_t(row * cols + col) * 3u + std::uint32_t(k);
    float v = 255.0f * rgb[2 - k];
    const std::uint32_t h1 = hash3(px, n.seed, 1u), h2 = hash3(px, n.seed, 2u);
    const int s = int((h1 & 0xFFFF) + (h1 >> 16) + (h2 & 0xFFFF) + (h2 >> 16)) - 131070;
    v += sigma * float(s) / 37837.0f;
    out[k] = cv::saturate_cast<uchar>(v);
  }
  return out;
}

TEST(Sensor, RowConversionMatchesPerPixelFormula) {
  const SensorNoise noise{2.5, true, 0x1234abcdu};
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> radiance(-0.2f, 1.3f);
  for (const int cols : {1, 5, 256, 257, 640, 1280}) {
    std::vector<cv::Vec3f> in(static_cast<size_t>(cols));
    for (cv::Vec3f& p : in) p = cv::Vec3f(radiance(rng), radiance(rng), radiance(rng));
    in[0] = cv::Vec3f(std::numeric_limits<float>::quiet_NaN(), 1e30f, -1e30f);
    std::vector<cv::Vec3b> out(static_cast<size_t>(cols));
    for (const int row : {0, 3, 719}) {
      radiance_row_to_bgr8(in.data(), row, cols, noise, out.data());
      for (int c = 0; c < cols; ++c)
        ASSERT_EQ(out[size_t(c)], reference_pixel(in[size_t(c)], row, c, cols, noise))
            << cols << " " << row << " " << c;
    }
  }
}

}  // namespace
}  // namespace nadir::sim
