// Chessboard detection: OpenCV's quad detector first (with its sub-pixel
// refinement sized to the board), the sector-based detector as a fallback.
#include "engine/stereo/chessboard.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace nadir {
namespace {

// The refinement window may cover at most this share of a square's side on
// each side of the corner (0.5 would reach the neighbouring corners).
constexpr double kWindowShareOfSquare = 0.4;
// OpenCV's calibration sample uses an 11x11 window at 640x480; larger windows
// gain nothing once they span several pixels of each edge.
constexpr int kMaxHalfWindowPx = 5;
constexpr int kMinHalfWindowPx = 2;

// The shortest distance between neighbouring corners (px): the side of the
// smallest square as imaged.
double min_corner_spacing_px(const std::vector<cv::Point2f>& c, cv::Size inner) {
  double best = 1e9;
  for (int r = 0; r < inner.height; ++r)
    for (int k = 0; k < inner.width; ++k) {
      const cv::Point2f p = c[std::size_t(r * inner.width + k)];
      if (k + 1 < inner.width)
        best = std::min(best, cv::norm(p - c[std::size_t(r * inner.width + k + 1)]));
      if (r + 1 < inner.height)
        best = std::min(best, cv::norm(p - c[std::size_t((r + 1) * inner.width + k)]));
    }
  return best;
}

// Spread of the offsets left[i] - right[j(i)] around their median: small when
// i and j(i) are the same physical corner (the offset is the disparity, which
// varies slowly over the board), large when the lists run in opposite orders.
double offset_spread_px(const std::vector<cv::Point2f>& left, const std::vector<cv::Point2f>& right,
                        bool reversed) {
  const std::size_t n = left.size();
  std::vector<float> dx(n), dy(n);
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2f d = left[i] - right[reversed ? n - 1 - i : i];
    dx[i] = d.x;
    dy[i] = d.y;
  }
  auto median = [](std::vector<float> v) {
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const float mx = median(dx), my = median(dy);
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += std::hypot(dx[i] - mx, dy[i] - my);
  return sum / double(n);
}

}  // namespace

std::vector<cv::Point3f> chessboard_object_points(const ChessboardSpec& board) {
  std::vector<cv::Point3f> points;
  points.reserve(std::size_t(board.inner_corners.area()));
  for (int r = 0; r < board.inner_corners.height; ++r)
    for (int c = 0; c < board.inner_corners.width; ++c)
      points.emplace_back(float(c * board.square_m), float(r * board.square_m), 0.f);
  return points;
}

std::optional<ChessboardCorners> find_chessboard_corners(const cv::Mat& image,
                                                         cv::Size inner_corners) {
  if (image.empty() || image.depth() != CV_8U || inner_corners.width < 2 ||
      inner_corners.height < 2)
    return std::nullopt;
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 1)
    grey = image;
  else
    return std::nullopt;

  ChessboardCorners out;
  const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE;
  if (cv::findChessboardCorners(grey, inner_corners, out.corners, flags)) {
    const double spacing = min_corner_spacing_px(out.corners, inner_corners);
    out.refine_half_window_px =
        std::clamp(int(kWindowShareOfSquare * spacing), kMinHalfWindowPx, kMaxHalfWindowPx);
    const int w = out.refine_half_window_px;
    cv::cornerSubPix(grey, out.corners, cv::Size(w, w), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 40, 0.001));
    return out;
  }
  // The sector-based detector finds boards the quad detector misses (blur,
  // uneven light) and localises its corners itself, to sub-pixel accuracy.
  if (cv::findChessboardCornersSB(
          grey, inner_corners, out.corners,
          cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY)) {
    out.sector_detector = true;
    return out;
  }
  return std::nullopt;
}

bool align_corner_order(const std::vector<cv::Point2f>& left, std::vector<cv::Point2f>& right) {
  if (left.size() != right.size() || left.size() < 2) return false;
  const double direct = offset_spread_px(left, right, false);
  const double reversed = offset_spread_px(left, right, true);
  if (reversed < 0.5 * direct) {
    std::reverse(right.begin(), right.end());
    return true;
  }
  return false;
}

}  // namespace nadir
