// Seeded procedural noise for the simulator: hashed lattice values (for
// pixel-exact, order-independent randomness) and smooth multi-scale fields.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <random>

namespace nadir::sim {

// A well-mixed 32-bit hash of (a, b, c) (splitmix-style).
std::uint32_t hash3(std::uint32_t a, std::uint32_t b, std::uint32_t c);

// Uniform in [0, 1) from a hash.
inline float hash_unit(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  return float(hash3(a, b, c) >> 8) * (1.0f / 16777216.0f);
}

// Smooth value noise in about [-1, 1] at a continuous 2-D point (lattice
// spacing 1), deterministic for a seed.
float value_noise(double x, double y, std::uint32_t seed);

// A rows x cols CV_32F field of smooth noise in about [-1, 1] whose features
// are wavelength_px samples apart (bicubic upsampling of a random lattice
// drawn from rng).
cv::Mat smooth_noise_field(int rows, int cols, double wavelength_px, std::mt19937& rng);

}  // namespace nadir::sim
