// Cable detection: height image, Sobel edges that never touch holes, a fine
// Hough accumulator scored in thesis units, and a ridge-shape check.
#include "engine/cables/cable_detector.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>

#include "engine/common/stopwatch.h"

namespace nadir {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Peaks this close to an already examined one (orientation, rho) are the same
// line seen through neighbouring cells (the accumulator's "butterfly" around a
// peak, and the cable's other edge): they are not examined again.
constexpr double kSameLineDeg = 3.0;
constexpr double kSameLinePx = 40.0;
// Keeps pathological clouds (noise everywhere) bounded in time and memory.
constexpr std::size_t kMaxCandidateCells = 50000;

// Height image over pixels. Holes (pixels without a finite, positive z) are
// marked invalid; their h is never read by an edge decision.
struct HeightImage {
  int width = 0, height = 0;
  std::vector<float> h;
  std::vector<float> z;
  std::vector<std::uint8_t> valid;
  int holes = 0;
};

// Focal length from the pinhole relation x/z = (col - cx) / f, least squares
// over a subsample of the points (it is one number for the whole cloud); it
// turns the cable width limit into pixels. 0 when x/y do not allow it.
double estimate_focal_px(const PointCloud& cloud) {
  const double cx = 0.5 * (cloud.width - 1), cy = 0.5 * (cloud.height - 1);
  double uu = 0, ux = 0;
  for (std::size_t k = 0; k < cloud.points.size(); k += 7) {
    const CloudPoint& pt = cloud.points[k];
    if (!std::isfinite(pt.z_m) || pt.z_m <= 0 || !std::isfinite(pt.x_m) || !std::isfinite(pt.y_m))
      continue;
    const double u = pt.col - cx, v = pt.row - cy;
    uu += u * u + v * v;
    ux += (u * pt.x_m + v * pt.y_m) / pt.z_m;
  }
  const double f = ux > 1e-9 ? uu / ux : 0.0;
  return std::isfinite(f) && f > 0 ? f : 0.0;
}

HeightImage make_height_image(const PointCloud& cloud, const CableParams& p) {
  HeightImage img;
  img.width = cloud.width;
  img.height = cloud.height;
  const std::size_t n = std::size_t(img.width) * std::size_t(img.height);
  img.h.assign(n, 0.0f);
  img.z.assign(n, 0.0f);
  img.valid.assign(n, 0);
  double z_sum = 0;
  std::size_t count = 0;
  for (const CloudPoint& pt : cloud.points) {
    if (pt.row >= img.height || pt.col >= img.width) continue;
    if (!std::isfinite(pt.z_m) || pt.z_m <= 0) continue;
    const std::size_t pix = std::size_t(pt.row) * std::size_t(img.width) + pt.col;
    if (img.valid[pix]) continue;  // a duplicate pixel: keep the first
    img.valid[pix] = 1;
    img.z[pix] = pt.z_m;
    z_sum += pt.z_m;
    ++count;
  }
  img.holes = int(n - count);
  if (count == 0) return img;
  const double mean_z = z_sum / double(count);
  for (std::size_t pix = 0; pix < n; ++pix) {
    if (!img.valid[pix]) continue;
    const double hv = (mean_z - img.z[pix]) * p.height_scale;
    img.h[pix] = float(std::max(hv, p.height_clamp));
  }
  return img;
}

// Edge pixels as parallel arrays (the Hough loop streams over col/row).
struct Edges {
  std::vector<float> col, row, g_col, g_row, z;
  std::size_t size() const { return col.size(); }
};

// Sobel |dh/dcol| + |dh/drow| over pixels whose 3x3 window is all points.
// Holes are neither filled high (the thesis' text: every hole border becomes
// an edge and 20 % holes flood the accumulator) nor left at the mean level
// (its code: a hole on ground far from the mean, or on a cable, is a step)
// nor filled from neighbours (nearest-fill moves a cable edge crossing a hole
// to the hole's middle). A window touching a hole is simply not an edge: it
// costs a cable about a quarter of its edge pixels and can never invent one.
Edges sobel_edges(const HeightImage& img, double threshold) {
  Edges e;
  const int w = img.width, hgt = img.height;
  if (w < 3 || hgt < 3) return e;
  // valid3[i][j]: pixels j-1, j, j+1 of row i are all points.
  std::vector<std::uint8_t> valid3(img.valid.size(), 0);
  for (int i = 0; i < hgt; ++i) {
    const std::uint8_t* v = &img.valid[std::size_t(i) * std::size_t(w)];
    std::uint8_t* o = &valid3[std::size_t(i) * std::size_t(w)];
    for (int j = 1; j + 1 < w; ++j) o[j] = std::uint8_t(v[j - 1] & v[j] & v[j + 1]);
  }
  const float thr = float(threshold);
  for (int i = 1; i + 1 < hgt; ++i) {
    const std::size_t base = std::size_t(i) * std::size_t(w);
    const float* up = &img.h[base - std::size_t(w)];
    const float* mid = &img.h[base];
    const float* dn = &img.h[base + std::size_t(w)];
    const std::uint8_t* vu = &valid3[base - std::size_t(w)];
    const std::uint8_t* vm = &valid3[base];
    const std::uint8_t* vd = &valid3[base + std::size_t(w)];
    for (int j = 1; j + 1 < w; ++j) {
      if (!(vu[j] & vm[j] & vd[j])) continue;
      const float gc =
          (up[j + 1] + 2 * mid[j + 1] + dn[j + 1]) - (up[j - 1] + 2 * mid[j - 1] + dn[j - 1]);
      const float gr = (dn[j - 1] + 2 * dn[j] + dn[j + 1]) - (up[j - 1] + 2 * up[j] + up[j + 1]);
      if (std::abs(gc) + std::abs(gr) <= thr) continue;
      e.col.push_back(float(j));
      e.row.push_back(float(i));
      e.g_col.push_back(gc);
      e.g_row.push_back(gr);
      e.z.push_back(img.z[base + std::size_t(j)]);
    }
  }
  return e;
}

// A line with its normal angle in [0, 180) and a signed rho: one value per
// line, which halves the voting against the thesis' [0, 360) x rho >= 0.
struct Line {
  double theta_deg = 0;
  double rho_px = 0;
  int votes = 0;
};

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

struct Accumulator {
  int n_theta = 0, n_rho = 0;
  double theta_step_deg = 0, rho_bin_px = 0, rho_offset_px = 0;
  int window = 1;  // fine rho bins a line's score sums over
  std::vector<std::uint32_t> score;

  Line line(std::size_t cell) const {
    const int t = int(cell / std::size_t(n_rho)), r = int(cell % std::size_t(n_rho));
    Line l;
    l.theta_deg = t * theta_step_deg;
    l.rho_px = (r + 0.5 * window) * rho_bin_px - rho_offset_px;
    l.votes = int(score[cell]);
    return l;
  }
};

Accumulator vote(const Edges& e, int width, int height, const CableParams& p) {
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
  acc.score.assign(std::size_t(acc.n_theta) * std::size_t(acc.n_rho), 0);
  const std::size_t n = e.size();
  std::vector<int> idx(n);
  std::vector<std::uint32_t> plain(std::size_t(acc.n_rho));
  const float inv_bin = float(1.0 / acc.rho_bin_px), offset = float(acc.rho_offset_px);
  for (int t = 0; t < acc.n_theta; ++t) {
    const float c = float(std::cos(t * acc.theta_step_deg * kDegToRad));
    const float s = float(std::sin(t * acc.theta_step_deg * kDegToRad));
    // Two passes: the index computation vectorises, the scatter cannot.
    for (std::size_t k = 0; k < n; ++k)
      idx[k] = int((e.col[k] * c + e.row[k] * s + offset) * inv_bin);
    std::uint32_t* row = &acc.score[std::size_t(t) * std::size_t(acc.n_rho)];
    for (std::size_t k = 0; k < n; ++k) ++row[idx[k]];
    // Sliding window one thesis rho bin wide.
    if (acc.window > 1) {
      std::copy(row, row + acc.n_rho, plain.begin());
      for (int k = 1; k < acc.window; ++k)
        for (int r = 0; r + k < acc.n_rho; ++r) row[r] += plain[std::size_t(r + k)];
    }
  }
  return acc;
}

// Shape of a candidate line: is it one edge of a thin raised ridge?
struct RidgeCheck {
  bool ok = false;
  double partner_offset_px = 0;  // signed, along the normal, to the other edge
};

RidgeCheck check_ridge(const Line& l, const Edges& e, int width, double focal_px, double band_px,
                       const CableParams& p) {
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
  std::vector<int> hist(std::size_t(std::ceil(max_w_px)) + 2, 0);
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

}  // namespace

CableDetection detect_cables(const PointCloud& cloud, const CableParams& p) {
  const Stopwatch clock;
  CableDetection out;
  if (cloud.width <= 0 || cloud.height <= 0 || p.theta_bins <= 0 || p.rho_bins <= 0) return out;
  const HeightImage img = make_height_image(cloud, p);
  out.hole_pixels = img.holes;
  const Edges edges = sobel_edges(img, p.sobel_threshold);
  out.edge_pixels = int(edges.size());
  if (edges.size() == 0) {
    out.elapsed_ms = clock.elapsed_ms();
    return out;
  }
  const Accumulator acc = vote(edges, img.width, img.height, p);
  const double thesis_rho_bin_px = std::hypot(double(img.width), double(img.height)) / p.rho_bins;
  const double rho_separation_px = p.secondary_min_rho_separation_bins * thesis_rho_bin_px;
  // Edge pixels of a line: the band its window covers, plus half a pixel for
  // the angle step.
  const double band_px = 0.5 * thesis_rho_bin_px + 0.5;

  std::vector<std::pair<std::uint32_t, std::size_t>> cells;
  for (std::size_t i = 0; i < acc.score.size(); ++i)
    if (acc.score[i] > std::uint32_t(std::max(0, p.min_votes))) cells.emplace_back(acc.score[i], i);
  auto stronger = [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  };
  if (cells.size() > kMaxCandidateCells) {
    std::nth_element(cells.begin(), cells.begin() + kMaxCandidateCells, cells.end(), stronger);
    cells.resize(kMaxCandidateCells);
  }
  std::sort(cells.begin(), cells.end(), stronger);

  std::vector<Line> examined;
  double focal_px = -1;  // estimated on the first shape check
  bool have_primary = false;
  Line primary;
  for (const auto& cell : cells) {
    if (int(examined.size()) >= p.max_candidate_lines) break;
    const Line l = acc.line(cell.second);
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
    if (have_primary) {
      // Sorted by votes: once below both ratios nothing later can pass.
      const double v = l.votes;
      if (v <= p.primary_ratio * out.best_votes && v <= p.secondary_ratio * out.best_votes) break;
      double dt = 0, dr = 0;
      line_difference(primary, l, dt, dr);
      const double thesis_dr = thesis_rho_difference(primary, l);
      // The thesis' 4/7 path asks for a rho 50 bins off, to keep the primary's
      // own artefacts out; a line that far off in orientation is no artefact
      // either (see CableParams), so it may take the 4/7 path too.
      const bool different =
          thesis_dr > rho_separation_px || dt > p.secondary_min_orientation_separation_deg;
      const bool accepted = v > p.primary_ratio * out.best_votes ||
                            (v > p.secondary_ratio * out.best_votes && different);
      if (!accepted || !different) continue;
    }
    RidgeCheck ridge;
    if (p.require_paired_edges) {
      if (focal_px < 0) focal_px = estimate_focal_px(cloud);
      ridge = check_ridge(l, edges, img.width, focal_px, band_px, p);
      if (!ridge.ok) {
        ++out.rejected_lines;
        continue;
      }
    }
    if (!have_primary) {
      have_primary = true;
      primary = l;
      out.best_votes = l.votes;
      out.cables.push_back(
          make_cable(l, ridge.partner_offset_px, CableClass::Primary, edges, band_px));
    } else {
      out.cables.push_back(
          make_cable(l, ridge.partner_offset_px, CableClass::Secondary, edges, band_px));
      break;
    }
  }
  out.elapsed_ms = clock.elapsed_ms();
  return out;
}

}  // namespace nadir
