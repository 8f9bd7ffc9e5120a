// Cable detection: height image, Sobel edges that never touch holes, a fine
// Hough accumulator scored in thesis units, and a ridge-shape check. Scratch
// memory comes from a CableScratch, so a reused one costs no fresh pages.
#include "engine/cables/cable_detector.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <numbers>

#include "engine/cables/cable_hough.h"
#include "engine/common/scratch_memory.h"
#include "engine/common/stopwatch.h"
#include "engine/common/vector_clones.h"

namespace nadir {
namespace {

using cable_hough::Accumulator;
using cable_hough::accumulator_for;
using cable_hough::Edges;
using cable_hough::Line;
using cable_hough::sort_candidates;
using cable_hough::vote;

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Peaks this close to an already examined one (orientation, rho) are the same
// line seen through neighbouring cells (the accumulator's "butterfly" around a
// peak, and the cable's other edge): they are not examined again.
constexpr double kSameLineDeg = 3.0;
constexpr double kSameLinePx = 40.0;
// The focal length is fitted on every 7th point: plenty for one number.
constexpr std::size_t kFocalStride = 7;

// Depth image over pixels: z, NaN where there is no point (no finite,
// positive z). Scratch memory, overwritten by every detection.
struct DepthImage {
  int width = 0, height = 0;
  const float* z = nullptr;
  double mean_z = 0;
  int holes = 0;
  double focal_uu = 0, focal_ux = 0;  // sums of the focal length fit
};

}  // namespace

struct CableScratch::Buffers {
  ScratchArray<float> depth;  // width x height
  // Three rolling image rows for the Sobel window: heights, their horizontal
  // smoothing and, per pixel, whether it and its left and right neighbours
  // are all points.
  std::vector<float> h_rows, hs_rows;  // heights, horizontally smoothed heights
  std::vector<std::int32_t> valid3_rows;
  std::vector<float> vertical, g_col, g_row;  // one row: vertical sums, gradients
  std::vector<std::int32_t> keep;             // one row: edge or not
  Edges edges;
  cable_hough::HoughScratch hough;
  std::vector<Line> examined;
  std::vector<int> hist;
};

CableScratch::CableScratch() : buffers_(std::make_unique<Buffers>()) {}
CableScratch::CableScratch(CableScratch&&) noexcept = default;
CableScratch& CableScratch::operator=(CableScratch&&) noexcept = default;
CableScratch::~CableScratch() = default;

namespace {

// Focal length from the pinhole relation x/z = (col - cx) / f, least squares
// over every 7th point (it is one number for the whole cloud); it turns the
// cable width limit into pixels. 0 when x/y do not allow it.
double focal_px(const DepthImage& img) {
  const double f = img.focal_ux > 1e-9 ? img.focal_uu / img.focal_ux : 0.0;
  return std::isfinite(f) && f > 0 ? f : 0.0;
}

// Whether a sum of `count` positive floats, the smallest z_min, is exact in
// double whatever the order: every such float is a whole multiple of the ulp
// of z_min, so every partial sum is too, and doubles hold such multiples
// exactly up to 2^53 of them. Then the sum of any grouping equals the plain
// left-to-right sum bit for bit. `sum` (as computed, within 1e-9 of the true
// sum for any count below 10^7) bounds every partial sum.
bool sum_is_exact(std::size_t count, float z_min, double sum) {
  if (count == 0) return true;
  if (count > 10'000'000) return false;
  const int ulp_exponent = std::max(std::ilogb(z_min) - 23, -149);
  return sum * (1 + 1e-9) <= std::ldexp(1.0, 53 + ulp_exponent);
}

// Sums over every 7th point for the focal length (see focal_px).
void focal_sums(const PointCloud& cloud, DepthImage& img) {
  const double cx = 0.5 * (cloud.width - 1), cy = 0.5 * (cloud.height - 1);
  double uu = 0, ux = 0;
  for (std::size_t k = 0; k < cloud.points.size(); k += kFocalStride) {
    const CloudPoint& pt = cloud.points[k];
    if (!std::isfinite(pt.z_m) || pt.z_m <= 0 || !std::isfinite(pt.x_m) || !std::isfinite(pt.y_m))
      continue;
    const double u = pt.col - cx, v = pt.row - cy;
    uu += u * u + v * v;
    ux += (u * pt.x_m + v * pt.y_m) / pt.z_m;
  }
  img.focal_uu = uu;
  img.focal_ux = ux;
}

// Pixels of the depth image that hold a z (not NaN).
NADIR_VECTOR_CLONES
std::size_t filled_pixels(const float* __restrict z, std::size_t n) {
  std::size_t filled = 0;
  for (std::size_t i = 0; i < n; ++i) filled += std::size_t(z[i] == z[i]);
  return filled;
}

// Scatters the points' z into the depth image and sums them in two chains.
// Stores blindly (the last point of a pixel wins) and counts afterwards:
// when as many pixels are filled as points were stored, no pixel had two
// and the image is the first-wins one. Returns false when that fails or the
// mean cannot be taken from the two chains exactly (see sum_is_exact).
bool scatter_depth(const PointCloud& cloud, float* z, DepthImage& img) {
  const std::size_t w = std::size_t(img.width);
  const std::size_t np = cloud.points.size();
  const CloudPoint* points = cloud.points.data();
  const unsigned width = unsigned(img.width), height = unsigned(img.height);
  double sum0 = 0, sum1 = 0;  // two chains, so the adds do not wait on each other
  std::size_t count = 0;
  std::uint32_t min_bits = 0x7f7fffffu;  // positive floats order as their bits do
  const auto visit = [&](const CloudPoint& pt, double& sum) {
    const float zv = pt.z_m;
    // z is positive and finite exactly when its bits, as an unsigned
    // integer, are in [1, 0x7f7fffff] (+0 and the sign bit below and above).
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(zv);
    if (!(int(pt.row < height) & int(pt.col < width) & int(bits - 1u < 0x7f7fffffu))) return;
    z[std::size_t(pt.row) * w + pt.col] = zv;
    sum += zv;
    ++count;
    min_bits = std::min(min_bits, bits);
  };
  std::size_t k = 0;
  for (; k + 2 <= np; k += 2) {
    visit(points[k], sum0);
    visit(points[k + 1], sum1);
  }
  if (k < np) visit(points[k], sum0);
  const std::size_t n = w * std::size_t(img.height);
  const std::size_t filled = filled_pixels(z, n);
  img.holes = int(n - filled);
  const double sum = sum0 + sum1;
  img.mean_z = count > 0 ? sum / double(count) : 0.0;
  return filled == count && sum_is_exact(count, std::bit_cast<float>(min_bits), sum);
}

// The first-wins image and the mean in point order, for clouds the fast
// scatter cannot take: a pixel with two points, or z spanning so many orders
// of magnitude that the sum depends on its order.
double sequential_depth(const PointCloud& cloud, float* z, std::size_t n, DepthImage& img) {
  std::memset(static_cast<void*>(z), 0xff, n * sizeof(float));
  const std::size_t w = std::size_t(cloud.width);
  double z_sum = 0;
  std::size_t count = 0;
  for (const CloudPoint& pt : cloud.points) {
    if (pt.row >= cloud.height || pt.col >= cloud.width) continue;
    if (!std::isfinite(pt.z_m) || pt.z_m <= 0) continue;
    float& slot = z[std::size_t(pt.row) * w + pt.col];
    if (slot == slot) continue;  // a duplicate pixel: keep the first
    slot = pt.z_m;
    z_sum += pt.z_m;
    ++count;
  }
  img.holes = int(n - count);
  return count > 0 ? z_sum / double(count) : 0.0;
}

// Fills the occlusion-shaped holes of the depth image (see
// CableParams::max_occlusion_fill_px). The matcher's reference is the left
// image, and the ground the right camera cannot see lies just left of a
// nearer thing there: along each row, a run of holes at most max_gap_px long
// whose left bound is a point at least as far as its right bound takes the
// left bound's z. Other holes (a nearer point on the left: no occlusion; the
// image's left or right edge: the band only the left camera sees) stay
// holes. The mean z is taken before, over points only.
void fill_occlusions(float* z, int width, int height, double max_gap_px) {
  if (!(max_gap_px >= 1)) return;
  const int max_gap = int(std::min<double>(max_gap_px, width));
  for (int i = 0; i < height; ++i) {
    float* row = z + std::size_t(i) * std::size_t(width);
    int last_point = -1;  // column of the last point seen
    for (int j = 0; j < width; ++j) {
      if (row[j] != row[j]) continue;
      const int gap = j - last_point - 1;
      if (last_point >= 0 && gap > 0 && gap <= max_gap && row[last_point] >= row[j]) {
        const float far = row[last_point];
        for (int k = last_point + 1; k < j; ++k) row[k] = far;
      }
      last_point = j;
    }
  }
}

// The depth image of the cloud and the mean of its z, taken as the sum in
// point order over the count. The same pass gathers the focal length's sums
// over every 7th point (see focal_px).
DepthImage make_depth_image(const PointCloud& cloud, const CableParams& p,
                            ScratchArray<float>& buffer) {
  DepthImage img;
  img.width = cloud.width;
  img.height = cloud.height;
  const std::size_t n = std::size_t(img.width) * std::size_t(img.height);
  float* z = buffer.fill_bytes(n, 0xff);  // all bits set: a NaN
  img.z = z;
  if (!scatter_depth(cloud, z, img)) img.mean_z = sequential_depth(cloud, z, n, img);
  fill_occlusions(z, img.width, img.height, p.max_occlusion_fill_px);
  focal_sums(cloud, img);
  return img;
}

// Heights of image row i, h = (mean z - z) * scale clamped from below (NaN
// at holes, never read there: an edge's whole window is points), their
// horizontal Sobel smoothing hs[j] = h[j-1] + 2 h[j] + h[j+1], and
// valid3[j] = -1 when pixels j-1, j, j+1 are points, else 0.
NADIR_VECTOR_CLONES
void height_row(const DepthImage& img, int i, const CableParams& p, float* __restrict h,
                float* __restrict hs, std::int32_t* __restrict valid3) {
  const int w = img.width;
  const float* __restrict z = img.z + std::size_t(i) * std::size_t(w);
  const double mean = img.mean_z, scale = p.height_scale, clamp = p.height_clamp;
  for (int j = 0; j < w; ++j) {
    const double hv = (mean - z[j]) * scale;
    h[j] = float(hv < clamp ? clamp : hv);  // std::max(hv, clamp)
  }
  valid3[0] = valid3[w - 1] = 0;
  for (int j = 1; j + 1 < w; ++j) {
    hs[j] = h[j - 1] + 2 * h[j] + h[j + 1];
    valid3[j] = -(std::int32_t(z[j - 1] == z[j - 1]) & std::int32_t(z[j] == z[j]) &
                  std::int32_t(z[j + 1] == z[j + 1]));
  }
}

// One row of the Sobel operator, in the association the plain 3x3 form has:
// g_col[j] = v[j+1] - v[j-1] with v = up + 2 mid + dn, g_row[j] = hs_dn[j]
// - hs_up[j]. keep[j] = -1 where the pixel's window is all points and
// |g_col| + |g_row| is not at most the threshold (so a NaN height counts, as
// it always did). Whether any is kept.
NADIR_VECTOR_CLONES
bool sobel_row(const float* __restrict up, const float* __restrict mid, const float* __restrict dn,
               const float* __restrict hs_up, const float* __restrict hs_dn,
               const std::int32_t* __restrict vu, const std::int32_t* __restrict vm,
               const std::int32_t* __restrict vd, int w, float thr, float* __restrict v,
               float* __restrict gcs, float* __restrict grs, std::int32_t* __restrict keep) {
  for (int j = 0; j < w; ++j) v[j] = up[j] + 2 * mid[j] + dn[j];
  std::int32_t any = 0;
  for (int j = 1; j + 1 < w; ++j) {
    const float gc = v[j + 1] - v[j - 1];
    const float gr = hs_dn[j] - hs_up[j];
    gcs[j] = gc;
    grs[j] = gr;
    const float m = std::abs(gc) + std::abs(gr);
    const std::int32_t strong =
        -(std::int32_t(m > thr) | std::int32_t(m != m) | std::int32_t(thr != thr));
    keep[j] = vu[j] & vm[j] & vd[j] & strong;
    any |= keep[j];
  }
  return any != 0;
}

// Sobel |dh/dcol| + |dh/drow| over pixels whose 3x3 window is all points.
// Holes are neither filled high (the thesis' text: every hole border becomes
// an edge and 20 % holes flood the accumulator) nor left at the mean level
// (its code: a hole on ground far from the mean, or on a cable, is a step)
// nor filled from neighbours (nearest-fill moves a cable edge crossing a hole
// to the hole's middle). A window touching a hole is simply not an edge: it
// costs a cable about a quarter of its edge pixels and can never invent one.
// Heights are made three rows at a time, so the image itself is only depth.
void sobel_edges(const DepthImage& img, const CableParams& p, CableScratch::Buffers& b) {
  Edges& e = b.edges;
  e.clear();
  const int w = img.width, hgt = img.height;
  if (w < 3 || hgt < 3) return;
  const std::size_t ws = std::size_t(w);
  b.h_rows.resize(3 * ws);
  b.hs_rows.resize(3 * ws);
  b.valid3_rows.resize(3 * ws);
  b.vertical.resize(ws);
  b.g_col.resize(ws);
  b.g_row.resize(ws);
  b.keep.resize(ws);
  const auto slot = [&](int i) { return std::size_t(i % 3) * ws; };
  const auto make_row = [&](int i) {
    height_row(img, i, p, &b.h_rows[slot(i)], &b.hs_rows[slot(i)], &b.valid3_rows[slot(i)]);
  };
  make_row(0);
  make_row(1);
  const float thr = float(p.sobel_threshold);
  for (int i = 1; i + 1 < hgt; ++i) {
    make_row(i + 1);
    const std::size_t u = slot(i - 1), m = slot(i), d = slot(i + 1);
    const bool any =
        sobel_row(&b.h_rows[u], &b.h_rows[m], &b.h_rows[d], &b.hs_rows[u], &b.hs_rows[d],
                  &b.valid3_rows[u], &b.valid3_rows[m], &b.valid3_rows[d], w, thr,
                  b.vertical.data(), b.g_col.data(), b.g_row.data(), b.keep.data());
    const float* gcs = b.g_col.data();
    const float* grs = b.g_row.data();
    const std::int32_t* keep = b.keep.data();
    if (!any) continue;
    const float* z = img.z + std::size_t(i) * ws;
    for (int j = 1; j + 1 < w; ++j) {
      if (!keep[j]) continue;
      e.col.push_back(float(j));
      e.row.push_back(float(i));
      e.g_col.push_back(gcs[j]);
      e.g_row.push_back(grs[j]);
      e.z.push_back(z[j]);
    }
  }
}

// Orientation difference (mod 180, [0, 90]) and rho difference of b against
// a, with b flipped to the representation nearest a's normal.
void line_difference(const Line& a, const Line& b, double& dtheta_deg, double& drho_px) {
  double tb = b.theta_deg, rb = b.rho_px;
  const double d = tb - a.theta_deg;
  if (d > 90) {
    tb -= 180;
    rb = -rb;
  } else if (d < -90) {
    tb += 180;
    rb = -rb;
  }
  dtheta_deg = std::abs(tb - a.theta_deg);
  drho_px = std::abs(rb - a.rho_px);
}

// The thesis' rho difference: both lines as rho >= 0.
double thesis_rho_difference(const Line& a, const Line& b) {
  return std::abs(std::abs(a.rho_px) - std::abs(b.rho_px));
}

// Shape of a candidate line: is it one edge of a thin raised ridge?
struct RidgeCheck {
  bool ok = false;
  double partner_offset_px = 0;  // signed, along the normal, to the other edge
  double pair_fraction = 0;      // partner votes / own votes
};

RidgeCheck check_ridge(const Line& l, const Edges& e, int width, double focal_px, double band_px,
                       const CableParams& p, std::vector<int>& hist) {
  RidgeCheck out;
  const double c = std::cos(l.theta_deg * kDegToRad), s = std::sin(l.theta_deg * kDegToRad);
  int own = 0;
  double g_sum = 0, z_min = 1e30;
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double d = e.col[k] * c + e.row[k] * s - l.rho_px;
    if (std::abs(d) > band_px) continue;
    ++own;
    g_sum += e.g_col[k] * c + e.g_row[k] * s;
    z_min = std::min(z_min, double(e.z[k]));
  }
  if (own == 0) return out;
  // The ridge rises from this edge towards `side` (h grows with nearness).
  const double side = g_sum >= 0 ? 1.0 : -1.0;
  const double max_w_px = (focal_px > 0 ? p.max_cable_width_m * focal_px / z_min : 0.1 * width) + 3;
  hist.assign(std::size_t(std::ceil(max_w_px)) + 2, 0);
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double t = side * (e.col[k] * c + e.row[k] * s - l.rho_px);
    if (t <= band_px || t >= max_w_px) continue;
    // The partner edge falls again: its gradient points back at this line.
    if (side * (e.g_col[k] * c + e.g_row[k] * s) >= 0) continue;
    ++hist[std::size_t(t)];
  }
  int best = 0;
  std::size_t best_at = 0;
  for (std::size_t b = 1; b + 1 < hist.size(); ++b) {
    const int sum = hist[b - 1] + hist[b] + hist[b + 1];
    if (sum > best) {
      best = sum;
      best_at = b;
    }
  }
  out.pair_fraction = double(best) / own;
  out.ok = best > 0 && double(best) >= p.min_pair_fraction * own;
  out.partner_offset_px = side * (double(best_at) + 0.5);
  return out;
}

Cable make_cable(const Line& l, double partner_offset_px, CableClass cls, const Edges& e,
                 double band_px) {
  Cable cable;
  cable.cls = cls;
  cable.votes = l.votes;
  cable.orientation_deg = std::fmod(l.theta_deg + 90.0, 180.0);
  const double c = std::cos(l.theta_deg * kDegToRad), s = std::sin(l.theta_deg * kDegToRad);
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double d = e.col[k] * c + e.row[k] * s - l.rho_px;
    const bool own = std::abs(d) <= band_px;
    const bool partner = partner_offset_px != 0 && std::abs(d - partner_offset_px) <= 1.5 &&
                         (e.g_col[k] * c + e.g_row[k] * s) * partner_offset_px < 0;
    if (own || partner) cable.pixels.push_back({std::uint16_t(e.row[k]), std::uint16_t(e.col[k])});
  }
  double theta = l.theta_deg, rho = l.rho_px + 0.5 * partner_offset_px;
  if (rho < 0) {
    theta += 180.0;
    rho = -rho;
  }
  cable.theta_deg = theta;
  cable.rho_px = rho;
  return cable;
}

// A reported cable: its strongest edge line and the signed offset to its
// other edge.
struct Reported {
  Line line;
  double partner_offset_px = 0;
};

// Share of the edge pixels that vote for l (within band_px of it) lying on
// the ridge of r (between r's two edges, band_px either side): a line
// through another cable's own pixels (a sagging cable seen as two lines at a
// few degrees, the butterfly around its peak) is that cable, a crossing
// cable shares only the pixels near the crossing.
double shared_support(const Line& l, const Reported& r, const Edges& e, double band_px) {
  const double c = std::cos(l.theta_deg * kDegToRad), s = std::sin(l.theta_deg * kDegToRad);
  const double rc = std::cos(r.line.theta_deg * kDegToRad);
  const double rs = std::sin(r.line.theta_deg * kDegToRad);
  const double lo = std::min(0.0, r.partner_offset_px) - band_px - 1;
  const double hi = std::max(0.0, r.partner_offset_px) + band_px + 1;
  int own = 0, shared = 0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    if (std::abs(e.col[k] * c + e.row[k] * s - l.rho_px) > band_px) continue;
    ++own;
    const double d = e.col[k] * rc + e.row[k] * rs - r.line.rho_px;
    shared += int(d >= lo && d <= hi);
  }
  return own > 0 ? double(shared) / own : 0.0;
}

// Whether candidate l passes the vote rule against the cables reported so
// far (the first of which, the primary, set out.best_votes), and if not,
// why. `stop` is set when no later (weaker) candidate can pass either.
CandidateVerdict vote_rule(const Line& l, const std::vector<Reported>& reported,
                           double rho_separation_px, double band_px, const Edges& edges,
                           const CableParams& p, const CableDetection& out, bool& stop) {
  const double v = l.votes, best = out.best_votes;
  if (p.thesis_vote_rule) {
    // Sorted by votes: once below both ratios nothing later can pass.
    if (v <= p.primary_ratio * best && v <= p.secondary_ratio * best) {
      stop = true;
      return CandidateVerdict::BelowRatio;
    }
    double dt = 0, dr = 0;
    line_difference(reported.front().line, l, dt, dr);
    const double thesis_dr = thesis_rho_difference(reported.front().line, l);
    // The thesis' 4/7 path asks for a rho 50 bins off, to keep the primary's
    // own artefacts out; a line that far off in orientation is no artefact
    // either (see CableParams), so it may take the 4/7 path too.
    const bool different =
        thesis_dr > rho_separation_px || dt > p.secondary_min_orientation_separation_deg;
    const bool accepted = v > p.primary_ratio * best || (v > p.secondary_ratio * best && different);
    if (!accepted) return CandidateVerdict::BelowRatio;
    return different ? CandidateVerdict::Cable : CandidateVerdict::NotDistinct;
  }
  if (v <= p.further_cable_ratio * best) {
    stop = true;
    return CandidateVerdict::BelowRatio;
  }
  for (const Reported& r : reported)
    if (shared_support(l, r, edges, band_px) > p.max_shared_support)
      return CandidateVerdict::NotDistinct;
  return CandidateVerdict::Cable;
}

// The vote rules over the candidates, strongest first, with the ridge-shape
// check: the primary cable, then up to max_cables - 1 further ones (the
// thesis' rule: at most one secondary).
void choose_cables(const DepthImage& img, const Accumulator& acc, const CableParams& p,
                   CableScratch::Buffers& b, CableDetection& out) {
  const Edges& edges = b.edges;
  const int width = img.width;
  const double thesis_rho_bin_px = std::hypot(double(width), double(img.height)) / p.rho_bins;
  const double rho_separation_px = p.secondary_min_rho_separation_bins * thesis_rho_bin_px;
  // Edge pixels of a line: the band its window covers, plus half a pixel for
  // the angle step.
  const double band_px = 0.5 * thesis_rho_bin_px + 0.5;
  const std::size_t max_cables = p.thesis_vote_rule ? 2 : std::size_t(std::max(1, p.max_cables));
  std::vector<Line>& examined = b.examined;
  examined.clear();
  std::vector<Reported> reported;
  reported.reserve(max_cables);
  const double focal = focal_px(img);
  for (const auto& cell : b.hough.cells) {
    if (int(examined.size()) >= p.max_candidate_lines) break;
    const Line l = acc.line(cell.second, cell.first);
    bool seen = false;
    for (const Line& x : examined) {
      double dt = 0, dr = 0;
      line_difference(x, l, dt, dr);
      if (dt <= kSameLineDeg && dr <= kSameLinePx) {
        seen = true;
        break;
      }
    }
    if (seen) continue;
    examined.push_back(l);
    CableCandidate candidate;
    candidate.orientation_deg = std::fmod(l.theta_deg + 90.0, 180.0);
    candidate.rho_px = l.rho_px;
    candidate.votes = l.votes;
    if (!reported.empty()) {
      bool stop = false;
      candidate.verdict = vote_rule(l, reported, rho_separation_px, band_px, edges, p, out, stop);
      if (candidate.verdict != CandidateVerdict::Cable) {
        out.candidates.push_back(candidate);
        if (stop) break;
        continue;
      }
    }
    RidgeCheck ridge;
    if (p.require_paired_edges) {
      ridge = check_ridge(l, edges, width, focal, band_px, p, b.hist);
      candidate.pair_fraction = ridge.pair_fraction;
      if (!ridge.ok) {
        ++out.rejected_lines;
        candidate.verdict = CandidateVerdict::NotRidge;
        out.candidates.push_back(candidate);
        continue;
      }
    }
    candidate.verdict = CandidateVerdict::Cable;
    out.candidates.push_back(candidate);
    const CableClass cls = reported.empty() ? CableClass::Primary : CableClass::Secondary;
    out.cables.push_back(make_cable(l, ridge.partner_offset_px, cls, edges, band_px));
    if (reported.empty()) out.best_votes = l.votes;
    reported.push_back({l, ridge.partner_offset_px});
    if (reported.size() >= max_cables) break;
  }
}

}  // namespace

CableDetection detect_cables(const PointCloud& cloud, const CableParams& p, CableScratch& scratch) {
  const Stopwatch clock;
  CableDetection out;
  if (cloud.width <= 0 || cloud.height <= 0 || p.theta_bins <= 0 || p.rho_bins <= 0) return out;
  CableScratch::Buffers& b = *scratch.buffers_;
  const DepthImage img = make_depth_image(cloud, p, b.depth);
  out.hole_pixels = img.holes;
  sobel_edges(img, p, b);
  out.edge_pixels = int(b.edges.size());
  if (b.edges.size() > 0) {
    const Accumulator acc = accumulator_for(img.width, img.height, p);
    vote(b.edges, acc, std::uint32_t(std::max(0, p.min_votes)), b.hough);
    sort_candidates(b.hough.cells);
    choose_cables(img, acc, p, b, out);
  }
  out.elapsed_ms = clock.elapsed_ms();
  return out;
}

CableDetection detect_cables(const PointCloud& cloud, const CableParams& p) {
  CableScratch scratch;
  return detect_cables(cloud, p, scratch);
}

}  // namespace nadir
