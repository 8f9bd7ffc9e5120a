// The Hough stage of cable detection (see cable_hough.h): a signed-rho
// accumulator over [0, 180), voted one angle at a time in four partial
// histograms, never held whole.
#include "engine/cables/cable_hough.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/common/vector_clones.h"

namespace nadir::cable_hough {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Keeps pathological clouds (noise everywhere) bounded in time and memory.
constexpr std::size_t kMaxCandidateCells = 50000;

// cos and sin (as floats) of every accumulator angle, kept while the angles
// stay the same.
void angle_table(const Accumulator& acc, HoughScratch& b) {
  if (b.table_step_deg == acc.theta_step_deg && b.cos_sin.size() == 2 * std::size_t(acc.n_theta))
    return;
  b.table_step_deg = acc.theta_step_deg;
  b.cos_sin.resize(2 * std::size_t(acc.n_theta));
  for (int t = 0; t < acc.n_theta; ++t) {
    b.cos_sin[2 * std::size_t(t)] = float(std::cos(t * acc.theta_step_deg * kDegToRad));
    b.cos_sin[2 * std::size_t(t) + 1] = float(std::sin(t * acc.theta_step_deg * kDegToRad));
  }
}

// The fine rho bin of every edge pixel at one angle.
NADIR_VECTOR_CLONES
void rho_indices(const float* __restrict col, const float* __restrict row, std::size_t n, float c,
                 float s, float offset, float inv_bin, int* __restrict idx) {
  for (std::size_t k = 0; k < n; ++k) idx[k] = int((col[k] * c + row[k] * s + offset) * inv_bin);
}

// plain = the sum of the four partial histograms; returns its largest bin.
NADIR_VECTOR_CLONES
std::uint32_t merge_partials(const std::uint32_t* __restrict h4, std::size_t n_rho,
                             std::uint32_t* __restrict plain) {
  std::uint32_t fullest = 0;
  for (std::size_t r = 0; r < n_rho; ++r) {
    plain[r] = h4[r] + h4[n_rho + r] + h4[2 * n_rho + r] + h4[3 * n_rho + r];
    fullest = std::max(fullest, plain[r]);
  }
  return fullest;
}

}  // namespace

Accumulator accumulator_for(int width, int height, const CableParams& p) {
  Accumulator acc;
  const int sub_t = std::max(1, p.theta_subdivisions);
  acc.window = std::max(1, p.rho_subdivisions);
  const double diag = std::hypot(double(width), double(height));
  acc.theta_step_deg = 360.0 / p.theta_bins / sub_t;
  acc.n_theta = std::max(1, int(std::lround(180.0 / acc.theta_step_deg)));
  acc.rho_bin_px = diag / p.rho_bins / acc.window;
  // Signed rho over [0, 180) lies in [-(width - 1), diag].
  acc.rho_offset_px = double(width) + acc.rho_bin_px;
  acc.n_rho = int(std::ceil((diag + acc.rho_offset_px) / acc.rho_bin_px)) + acc.window + 2;
  return acc;
}

// Votes every edge pixel at every angle and collects (score, cell) for the
// cells scoring above min_votes, in cell order. A row whose fullest fine bin
// times the window cannot pass min_votes is not scored at all.
void vote(const Edges& e, const Accumulator& acc, std::uint32_t min_votes, HoughScratch& b) {
  b.cells.clear();
  const std::size_t n = e.size(), n_rho = std::size_t(acc.n_rho);
  b.rho_index.resize(n);
  b.partial.resize(4 * n_rho);
  b.plain.resize(n_rho);
  b.score.resize(n_rho);
  std::uint32_t* __restrict h4 = b.partial.data();
  int* __restrict idx = b.rho_index.data();
  std::uint32_t* __restrict plain = b.plain.data();
  std::uint32_t* __restrict score = b.score.data();
  const float* __restrict col = e.col.data();
  const float* __restrict row = e.row.data();
  const float inv_bin = float(1.0 / acc.rho_bin_px), offset = float(acc.rho_offset_px);
  const std::size_t window = std::size_t(acc.window);
  angle_table(acc, b);
  for (int t = 0; t < acc.n_theta; ++t) {
    const float c = b.cos_sin[2 * std::size_t(t)], s = b.cos_sin[2 * std::size_t(t) + 1];
    // Two passes: the index computation vectorises, the scatter cannot.
    rho_indices(col, row, n, c, s, offset, inv_bin, idx);
    // Neighbouring edge pixels often share a bin: four histograms keep the
    // increments independent of each other.
    std::fill(h4, h4 + 4 * n_rho, 0u);
    std::size_t k = 0;
    for (; k + 4 <= n; k += 4) {
      ++h4[idx[k]];
      ++h4[n_rho + std::size_t(idx[k + 1])];
      ++h4[2 * n_rho + std::size_t(idx[k + 2])];
      ++h4[3 * n_rho + std::size_t(idx[k + 3])];
    }
    for (; k < n; ++k) ++h4[idx[k]];
    const std::uint32_t fullest = merge_partials(h4, n_rho, plain);
    if (std::uint64_t(fullest) * window <= min_votes) continue;
    // Sliding window one thesis rho bin wide.
    std::copy(plain, plain + n_rho, score);
    for (std::size_t shift = 1; shift < window; ++shift)
      for (std::size_t r = 0; r + shift < n_rho; ++r) score[r] += plain[r + shift];
    const std::size_t base = std::size_t(t) * n_rho;
    for (std::size_t r = 0; r < n_rho; ++r)
      if (score[r] > min_votes) b.cells.emplace_back(score[r], base + r);
  }
}

// The candidate cells strongest first (ties: lower cell first), at most
// kMaxCandidateCells of them.
void sort_candidates(std::vector<std::pair<std::uint32_t, std::size_t>>& cells) {
  auto stronger = [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  };
  if (cells.size() > kMaxCandidateCells) {
    std::nth_element(cells.begin(), cells.begin() + kMaxCandidateCells, cells.end(), stronger);
    cells.resize(kMaxCandidateCells);
  }
  std::sort(cells.begin(), cells.end(), stronger);
}

}  // namespace nadir::cable_hough
