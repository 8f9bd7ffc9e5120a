// Chessboard calibration targets: the board's geometry and the detection of
// its inner corners in an image, refined to sub-pixel accuracy.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace nadir {

// A printed chessboard: `inner_corners` counts the corners where four squares
// meet (columns x rows, e.g. 9x6 for a board of 10x7 squares); `square_m` is
// the side of one square, which sets the scale of the whole calibration (the
// baseline comes out in the same unit).
struct ChessboardSpec {
  cv::Size inner_corners{9, 6};
  double square_m = 0.025;
};

// The board's corners in its own plane (z = 0), row by row, metres: the
// order find_chessboard_corners() returns them in.
std::vector<cv::Point3f> chessboard_object_points(const ChessboardSpec& board);

struct ChessboardCorners {
  std::vector<cv::Point2f> corners;  // row by row, as chessboard_object_points()
  // Half side of the sub-pixel refinement window (px): kept under half a
  // square so the window never reaches the next corner.
  int refine_half_window_px = 0;
  bool sector_detector = false;  // found only by OpenCV's sector-based detector
};

// Finds all inner corners of the board in an 8-bit grey or BGR image and
// refines them (cv::cornerSubPix). Nullopt when the whole board is not found
// (a partly hidden board is no use for calibration).
std::optional<ChessboardCorners> find_chessboard_corners(const cv::Mat& image,
                                                         cv::Size inner_corners);

// The two detections of one board seen by a side-by-side pair should list
// the corners in the same order; for a board that looks alike turned by 180
// degrees, the detector can return one list reversed. Reverses `right` when
// that matches the left list far better (rows of corresponding corners agree).
// Returns true when it reversed.
bool align_corner_order(const std::vector<cv::Point2f>& left, std::vector<cv::Point2f>& right);

}  // namespace nadir
