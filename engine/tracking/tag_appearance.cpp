// Appearance search: multi-scale normalised correlation on a pyramid level,
// then a dark-square quad fit where the tag is large enough to have corners.
#include "engine/tracking/tag_appearance.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace nadir {
namespace {

cv::Mat grey_crop(const cv::Mat& image, const cv::Rect& r) {
  cv::Mat out;
  const cv::Mat view = image(r);
  if (image.channels() == 3)
    cv::cvtColor(view, out, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4)
    cv::cvtColor(view, out, cv::COLOR_BGRA2GRAY);
  else
    out = view;
  return out;
}

// Vertex of the parabola through (-1, l), (0, c), (1, r); 0 when flat.
double parabola_peak(double l, double c, double r) {
  const double d = l - 2 * c + r;
  if (!(d < 0)) return 0.0;
  return std::clamp(0.5 * (l - r) / d, -1.0, 1.0);
}

double shoelace(const TagCorners& c) {
  double s = 0;
  for (int i = 0; i < 4; ++i) s += c[i].x * c[(i + 1) % 4].y - c[(i + 1) % 4].x * c[i].y;
  return s;
}

cv::Point2d diagonal_intersection(const TagCorners& c) {
  const cv::Point2d p = c[0], r = c[2] - c[0], q = c[1], s = c[3] - c[1];
  const double den = r.x * s.y - r.y * s.x;
  if (std::abs(den) < 1e-9) return (c[0] + c[1] + c[2] + c[3]) * 0.25;
  const double t = ((q.x - p.x) * s.y - (q.y - p.y) * s.x) / den;
  return p + r * t;
}

struct ScaleMatch {
  bool ok = false;
  double corr = -2.0;
  cv::Point2d center_px;
  double score = -1e9;  // corr less the prior's penalty
};

// Correlation given up per (distance / prior_sigma)^2 from the prediction:
// 0.02 at one sigma, 0.18 at three, 0.5 at five.
constexpr double kPriorWeight = 0.02;

// The dark square around `center`: outer contour of Otsu's dark region,
// simplified to 4 vertices, in the library's corner order nearest `expected`.
bool fit_dark_square(const cv::Mat& image, cv::Point2d center, double edge_px,
                     const TagCorners& expected, TagCorners* out) {
  const double half = 0.8 * edge_px;
  cv::Rect r(int(std::floor(center.x - half)), int(std::floor(center.y - half)),
             int(std::ceil(2 * half)) + 1, int(std::ceil(2 * half)) + 1);
  r &= cv::Rect(0, 0, image.cols, image.rows);
  if (r.width < 6 || r.height < 6) return false;
  const cv::Mat grey = grey_crop(image, r);
  cv::Mat dark;
  cv::threshold(grey, dark, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(dark, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  // Contour points are pixel centres (OpenCV frame) of the region's own pixels.
  const cv::Point2f local(float(center.x - r.x - 0.5), float(center.y - r.y - 0.5));
  const double expected_area = edge_px * edge_px;
  int best = -1;
  double best_area = 0;
  for (int i = 0; i < int(contours.size()); ++i) {
    const double a = cv::contourArea(contours[i]);
    if (a < 0.35 * expected_area || a > 1.8 * expected_area) continue;
    if (cv::pointPolygonTest(contours[i], local, false) < 0) continue;
    if (a > best_area) best_area = a, best = i;
  }
  if (best < 0) return false;
  std::vector<cv::Point> hull, poly;
  cv::convexHull(contours[best], hull);
  cv::approxPolyDP(hull, poly, 0.07 * cv::arcLength(hull, true), true);
  if (poly.size() != 4 || !cv::isContourConvex(poly)) return false;
  TagCorners q;
  cv::Point2d mean(0, 0);
  for (int k = 0; k < 4; ++k) {
    q[k] = cv::Point2d(poly[k].x + r.x + 0.5, poly[k].y + r.y + 0.5);
    mean += q[k] * 0.25;
  }
  // The contour runs through the border pixels' centres: the edge itself lies
  // half a pixel further out (a diagonal step of sqrt(0.5) at a corner).
  for (cv::Point2d& p : q) {
    const cv::Point2d d = p - mean;
    const double n = std::hypot(d.x, d.y);
    if (n > 1e-9) p += d * (0.7071 / n);
  }
  if (shoelace(q) > 0) std::swap(q[1], q[3]);  // the library's order is counter-clockwise on screen
  int best_shift = 0;
  double best_cost = 1e300;
  for (int s = 0; s < 4; ++s) {
    double cost = 0;
    for (int k = 0; k < 4; ++k) {
      const cv::Point2d d = q[(k + s) % 4] - expected[k];
      cost += d.dot(d);
    }
    if (cost < best_cost) best_cost = cost, best_shift = s;
  }
  for (int k = 0; k < 4; ++k) (*out)[k] = q[(k + best_shift) % 4];
  return true;
}

}  // namespace

Expected<TagAppearance> capture_appearance(const cv::Mat& image, const TagDetection& tag,
                                           double context_ratio) {
  if (image.empty() || image.depth() != CV_8U)
    return Error{"tag appearance: empty or non-8-bit image"};
  double hx = 0, hy = 0;
  for (const cv::Point2d& p : tag.corners_px) {
    hx = std::max(hx, std::abs(p.x - tag.center_px.x));
    hy = std::max(hy, std::abs(p.y - tag.center_px.y));
  }
  hx *= context_ratio;
  hy *= context_ratio;
  const int x0 = int(std::floor(tag.center_px.x - hx)), y0 = int(std::floor(tag.center_px.y - hy));
  const int x1 = int(std::ceil(tag.center_px.x + hx)), y1 = int(std::ceil(tag.center_px.y + hy));
  if (x0 < 0 || y0 < 0 || x1 > image.cols || y1 > image.rows || x1 - x0 < 4 || y1 - y0 < 4)
    return Error{"tag appearance: the tag and its ring are not inside the image"};
  TagAppearance a;
  a.patch = grey_crop(image, cv::Rect(x0, y0, x1 - x0, y1 - y0)).clone();
  a.center_in_patch = tag.center_px - cv::Point2d(x0, y0);
  a.edge_px = std::sqrt(std::max(1e-9, corner_polygon_area_px(tag.corners_px)));
  for (int k = 0; k < 4; ++k) a.corners_from_center_px[k] = tag.corners_px[k] - tag.center_px;
  return a;
}

AppearanceMatch find_appearance(const cv::Mat& image, const TagAppearance& app,
                                const AppearanceSearch& search) {
  AppearanceMatch m;
  if (image.empty() || app.patch.empty() || !(search.predicted_edge_px > 0)) return m;
  const cv::Rect window = search.window_px & cv::Rect(0, 0, image.cols, image.rows);
  if (window.width < 4 || window.height < 4) return m;
  // Match where the tag spans <= 24 px: the correlation then costs the same
  // for a tag of 20 or 400 px, and small sizes keep full resolution.
  int level = 0;
  while (search.predicted_edge_px / double(1 << level) > 24.0 && level < 5) ++level;
  cv::Mat grey = grey_crop(image, window);
  double sx = 1.0, sy = 1.0;
  if (level > 0) {
    const double s = 1.0 / double(1 << level);
    const cv::Size dsize(std::max(1, int(std::lround(window.width * s))),
                         std::max(1, int(std::lround(window.height * s))));
    cv::Mat small;
    cv::resize(grey, small, dsize, 0, 0, cv::INTER_AREA);
    grey = small;
    sx = double(dsize.width) / window.width;
    sy = double(dsize.height) / window.height;
  }
  const double scales[3] = {0.92, 1.0, 1.08};
  ScaleMatch matches[3];
  cv::Mat templ, result;
  for (int i = 0; i < 3; ++i) {
    const double t = search.predicted_edge_px * scales[i] / app.edge_px;
    const int tw = int(std::lround(app.patch.cols * t * sx));
    const int th = int(std::lround(app.patch.rows * t * sy));
    if (tw < 3 || th < 3 || tw > grey.cols || th > grey.rows) continue;
    cv::resize(app.patch, templ, cv::Size(tw, th), 0, 0,
               tw < app.patch.cols ? cv::INTER_AREA : cv::INTER_LINEAR);
    cv::matchTemplate(grey, templ, result, cv::TM_CCOEFF_NORMED);
    const double tsx = double(tw) / app.patch.cols, tsy = double(th) / app.patch.rows;
    // Result pixel (x, y) puts the tag centre at window + ((x, y) + c) / s.
    const cv::Point2d c_in_templ(app.center_in_patch.x * tsx, app.center_in_patch.y * tsy);
    double max_v = 0, penalty = 0;
    cv::Point loc;
    if (search.prior_sigma_px > 0) {
      // Where the prediction is trusted: a lookalike several sigma away
      // must correlate much better than the tag near the prediction.
      cv::Mat score(result.size(), CV_32FC1);
      const double k = kPriorWeight / (search.prior_sigma_px * search.prior_sigma_px);
      for (int y = 0; y < result.rows; ++y) {
        const float* r = result.ptr<float>(y);
        float* o = score.ptr<float>(y);
        const double dy = window.y + (y + c_in_templ.y) / sy - search.predicted_center_px.y;
        for (int x = 0; x < result.cols; ++x) {
          const double dx = window.x + (x + c_in_templ.x) / sx - search.predicted_center_px.x;
          o[x] = float(r[x] - k * (dx * dx + dy * dy));
        }
      }
      double best_score = 0;
      cv::minMaxLoc(score, nullptr, &best_score, nullptr, &loc);
      max_v = result.at<float>(loc);
      penalty = max_v - best_score;
    } else {
      cv::minMaxLoc(result, nullptr, &max_v, nullptr, &loc);
    }
    if (!std::isfinite(max_v)) continue;
    cv::Point2d sub(loc.x, loc.y);
    if (loc.x > 0 && loc.x + 1 < result.cols)
      sub.x += parabola_peak(result.at<float>(loc.y, loc.x - 1), float(max_v),
                             result.at<float>(loc.y, loc.x + 1));
    if (loc.y > 0 && loc.y + 1 < result.rows)
      sub.y += parabola_peak(result.at<float>(loc.y - 1, loc.x), float(max_v),
                             result.at<float>(loc.y + 1, loc.x));
    const cv::Point2d c_level(sub.x + c_in_templ.x, sub.y + c_in_templ.y);
    matches[i] = {true, max_v, cv::Point2d(window.x + c_level.x / sx, window.y + c_level.y / sy),
                  max_v - penalty};
  }
  int best = -1;
  for (int i = 0; i < 3; ++i)
    if (matches[i].ok && (best < 0 || matches[i].score > matches[best].score)) best = i;
  if (best < 0) return m;
  double scale = scales[best];
  if (best == 1 && matches[0].ok && matches[2].ok)
    scale = 1.0 + 0.08 * parabola_peak(matches[0].corr, matches[1].corr, matches[2].corr);
  m.found = true;
  m.correlation = matches[best].corr;
  m.center_px = matches[best].center_px;
  m.edge_px = search.predicted_edge_px * scale;
  m.pyramid_level = level;
  const double k = m.edge_px / app.edge_px;
  for (int i = 0; i < 4; ++i) m.corners_px[i] = m.center_px + app.corners_from_center_px[i] * k;
  TagCorners quad;
  if (m.edge_px >= search.min_quad_edge_px &&
      fit_dark_square(image, m.center_px, m.edge_px, m.corners_px, &quad)) {
    const double quad_edge = std::sqrt(corner_polygon_area_px(quad));
    const cv::Point2d quad_center = diagonal_intersection(quad);
    const cv::Point2d d = quad_center - m.center_px;
    if (std::hypot(d.x, d.y) < 0.3 * m.edge_px && std::abs(quad_edge / m.edge_px - 1.0) < 0.25) {
      m.corners_px = quad;
      m.center_px = quad_center;
      m.edge_px = quad_edge;
      m.quad_fitted = true;
    }
  }
  return m;
}

}  // namespace nadir
