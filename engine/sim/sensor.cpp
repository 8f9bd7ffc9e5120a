// Radiance -> 8-bit BGR with hashed sensor noise (see sensor.h): the sum of
// four 16-bit uniforms from two hashes per channel, scaled to the sigma.
#include "engine/sim/sensor.h"

#include "engine/sim/noise.h"

namespace nadir::sim {

void radiance_row_to_bgr8(const cv::Vec3f* in, int row, int cols, const SensorNoise& noise,
                          cv::Vec3b* out) {
  if (!noise.enabled || !(noise.sigma_dn > 0)) {
    for (int c = 0; c < cols; ++c)
      for (int k = 0; k < 3; ++k) out[c][k] = cv::saturate_cast<uchar>(255.0f * in[c][2 - k]);
    return;
  }
  const float sigma = float(noise.sigma_dn);
  // hash3(px, seed, 1) and hash3(px, seed, 2) with the constant part hoisted.
  const std::uint64_t key1 = hash3_key(noise.seed, 1u), key2 = hash3_key(noise.seed, 2u);
  std::uint32_t px = std::uint32_t(row * cols) * 3u;
  for (int c = 0; c < cols; ++c) {
    for (int k = 0; k < 3; ++k, ++px) {
      float v = 255.0f * in[c][2 - k];  // RGB -> BGR
      const std::uint64_t a = hash3_key(px);
      const std::uint32_t h1 = hash3_mix(a ^ key1), h2 = hash3_mix(a ^ key2);
      // Sum of 4 uniforms on [0, 65536): mean 131070, std 37837. Integers
      // below 2^24 are exact in float, so summing them as integers gives the
      // float sum of the four, and subtracting the mean is exact too.
      const int s = int((h1 & 0xFFFF) + (h1 >> 16) + (h2 & 0xFFFF) + (h2 >> 16)) - 131070;
      v += sigma * float(s) / 37837.0f;
      out[c][k] = cv::saturate_cast<uchar>(v);
    }
  }
}

cv::Mat radiance_to_bgr8(const cv::Mat& radiance, const SensorNoise& noise) {
  CV_Assert(radiance.type() == CV_32FC3);
  cv::Mat out(radiance.size(), CV_8UC3);
  for (int r = 0; r < radiance.rows; ++r)
    radiance_row_to_bgr8(radiance.ptr<cv::Vec3f>(r), r, radiance.cols, noise,
                         out.ptr<cv::Vec3b>(r));
  return out;
}

}  // namespace nadir::sim
