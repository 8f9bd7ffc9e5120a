// Seeded procedural noise (see noise.h).
#include "engine/sim/noise.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace nadir::sim {

std::uint32_t hash3(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  std::uint64_t z = (std::uint64_t(a) * 0x9E3779B97F4A7C15ull) ^
                    (std::uint64_t(b) * 0xC2B2AE3D27D4EB4Full) ^
                    (std::uint64_t(c) * 0x165667B19E3779F9ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return std::uint32_t(z ^ (z >> 32));
}

float value_noise(double x, double y, std::uint32_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = std::uint32_t(std::int64_t(fx)), iy = std::uint32_t(std::int64_t(fy));
  const float u = float(x - fx), v = float(y - fy);
  const float su = u * u * (3 - 2 * u), sv = v * v * (3 - 2 * v);
  const float a = hash_unit(ix, iy, seed), b = hash_unit(ix + 1, iy, seed);
  const float c = hash_unit(ix, iy + 1, seed), d = hash_unit(ix + 1, iy + 1, seed);
  const float top = a + (b - a) * su, bottom = c + (d - c) * su;
  return 2.0f * (top + (bottom - top) * sv) - 1.0f;
}

cv::Mat smooth_noise_field(int rows, int cols, double wavelength_px, std::mt19937& rng) {
  const double wl = std::max(1.0, wavelength_px);
  const int lr = std::max(2, int(std::ceil(rows / wl)) + 1);
  const int lc = std::max(2, int(std::ceil(cols / wl)) + 1);
  cv::Mat lattice(lr, lc, CV_32F);
  std::uniform_real_distribution<float> uni(-1.0f, 1.0f);
  for (int r = 0; r < lr; ++r)
    for (int c = 0; c < lc; ++c) lattice.at<float>(r, c) = uni(rng);
  if (wl <= 1.0) return lattice(cv::Rect(0, 0, cols, rows)).clone();
  cv::Mat up;
  cv::resize(lattice, up,
             cv::Size(int(std::lround((lc - 1) * wl)) + 1, int(std::lround((lr - 1) * wl)) + 1), 0,
             0, cv::INTER_CUBIC);
  return up(cv::Rect(0, 0, std::min(cols, up.cols), std::min(rows, up.rows))).clone();
}

}  // namespace nadir::sim
