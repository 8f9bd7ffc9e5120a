// Radiance -> 8-bit BGR with hashed sensor noise (see sensor.h): the sum of
// four 16-bit uniforms from two hashes per channel, scaled to the sigma.
// The hashes of a row are drawn in one plain integer loop (vectorised, with
// an AVX2 clone), then added and rounded four values at a time; the values
// are those of the per-pixel formula, bit for bit.
#include "engine/sim/sensor.h"

#include <algorithm>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "engine/common/vector_clones.h"
#include "engine/sim/noise.h"

namespace nadir::sim {
namespace {

// Values per chunk of a row: the hashes' scratch stays in L1.
constexpr int kChunk = 768;

// s[q] = the centred sum of four 16-bit uniforms of channel value px0 + q:
// hash3(px, seed, 1) and hash3(px, seed, 2) with the constant part hoisted
// (key1, key2). Sum of 4 uniforms on [0, 65536): mean 131070. Integers below
// 2^24 are exact in float, so the float sum of the four is this integer.
NADIR_VECTOR_CLONES
void noise_sums(std::uint32_t px0, int n, std::uint64_t key1, std::uint64_t key2,
                std::int32_t* __restrict s) {
  for (int q = 0; q < n; ++q) {
    const std::uint64_t a = hash3_key(px0 + std::uint32_t(q));
    const std::uint32_t h1 = hash3_mix(a ^ key1), h2 = hash3_mix(a ^ key2);
    s[q] = std::int32_t((h1 & 0xFFFF) + (h1 >> 16) + (h2 & 0xFFFF) + (h2 >> 16)) - 131070;
  }
}

// out[q] = saturate_cast<uchar>(v[q]) for n values, 16 at a time where SSE2
// is there: cvtps2dq rounds to nearest even as cvRound does, and out-of-range or NaN
// values give INT_MIN there as in cvRound, which the saturating packs clamp.
void round_to_u8(const float* v, int n, std::uint8_t* out) {
  int q = 0;
#if defined(__SSE2__)
  for (; q + 16 <= n; q += 16) {
    const __m128i a = _mm_cvtps_epi32(_mm_loadu_ps(v + q));
    const __m128i b = _mm_cvtps_epi32(_mm_loadu_ps(v + q + 4));
    const __m128i c = _mm_cvtps_epi32(_mm_loadu_ps(v + q + 8));
    const __m128i d = _mm_cvtps_epi32(_mm_loadu_ps(v + q + 12));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + q),
                     _mm_packus_epi16(_mm_packs_epi32(a, b), _mm_packs_epi32(c, d)));
  }
#endif
  for (; q < n; ++q) out[q] = cv::saturate_cast<uchar>(v[q]);
}

}  // namespace

void radiance_row_to_bgr8(const cv::Vec3f* in, int row, int cols, const SensorNoise& noise,
                          cv::Vec3b* out) {
  if (!noise.enabled || !(noise.sigma_dn > 0)) {
    for (int c = 0; c < cols; ++c)
      for (int k = 0; k < 3; ++k) out[c][k] = cv::saturate_cast<uchar>(255.0f * in[c][2 - k]);
    return;
  }
  const float sigma = float(noise.sigma_dn);
  const std::uint64_t key1 = hash3_key(noise.seed, 1u), key2 = hash3_key(noise.seed, 2u);
  alignas(64) std::int32_t sums[kChunk];
  alignas(64) float v[kChunk];
  const std::uint32_t px_row = std::uint32_t(row * cols) * 3u;
  const float* rgb = &in[0][0];
  std::uint8_t* bgr = &out[0][0];
  const int n = 3 * cols;
  for (int q0 = 0; q0 < n; q0 += kChunk) {  // kChunk is a multiple of 3: whole pixels
    const int m = std::min(kChunk, n - q0);
    noise_sums(px_row + std::uint32_t(q0), m, key1, key2, sums);
    for (int q = 0; q < m; q += 3)
      for (int k = 0; k < 3; ++k)  // RGB -> BGR
        v[q + k] = 255.0f * rgb[q0 + q + 2 - k] + sigma * float(sums[q + k]) / 37837.0f;
    round_to_u8(v, m, bgr + q0);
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
