// Seeded procedural noise (see noise.h).
#include "engine/sim/noise.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace nadir::sim {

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
