// Seeded procedural noise for the simulator: hashed lattice values (for
// pixel-exact, order-independent randomness) and smooth multi-scale fields.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <random>

namespace nadir::sim {

// A well-mixed 32-bit hash of (a, b, c) (splitmix-style). Inline: the
// renderer draws two per pixel channel.
inline std::uint32_t hash3_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return std::uint32_t(z ^ (z >> 32));
}
inline std::uint64_t hash3_key(std::uint32_t a) { return std::uint64_t(a) * 0x9E3779B97F4A7C15ull; }
inline std::uint64_t hash3_key(std::uint32_t b, std::uint32_t c) {
  return (std::uint64_t(b) * 0xC2B2AE3D27D4EB4Full) ^ (std::uint64_t(c) * 0x165667B19E3779F9ull);
}
inline std::uint32_t hash3(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  return hash3_mix(hash3_key(a) ^ hash3_key(b, c));
}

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
