// StereoCalibration: the intrinsics and relative pose of a stereo rig, read
// from and written to OpenCV YAML (K1 D1 K2 D2 R T, image_width, image_height).
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "engine/common/expected.h"

namespace nadir {

// OpenCV's conventions (as cv::stereoCalibrate produces them): K are 3x3
// camera matrices in pixels, D distortion coefficients (1xN, N = 4, 5, 8, 12
// or 14; zeros for none), and R, T map a point from the left camera's frame to
// the right one's: X_right = R * X_left + T, T in metres. A right camera
// mounted at +B along the left camera's x axis therefore has T = (-B, 0, 0).
// All matrices are CV_64F.
struct StereoCalibration {
  cv::Mat K1, D1, K2, D2, R, T;
  cv::Size image_size;  // pixels, the size both cameras deliver
  std::string comment;  // free text kept in the file (e.g. how it was made)

  // Distance between the two optical centres, metres (|T|).
  double baseline_m() const;
};

// An ideal, already rectified rig: two identical distortion-free pinholes with
// square pixels, the principal point at the image centre ((w-1)/2, (h-1)/2 in
// OpenCV's pixel-centre convention), focal length from the horizontal field
// of view (f_px = (w/2) / tan(hfov/2)), the right camera at +baseline along x.
StereoCalibration make_ideal_stereo_rig(int width_px, int height_px, double hfov_deg,
                                        double baseline_m);

// A rig whose images come already rectified (e.g. a public stereo data set):
// both cameras K = [f 0 cx; 0 f cy], no distortion, the right one at
// +baseline along x. Rectifying with it changes no pixel.
StereoCalibration make_rectified_stereo_rig(cv::Size size, double f_px, double baseline_m,
                                            double cx_px, double cy_px);

// Reads an OpenCV YAML (or XML/JSON) calibration file and checks it: every
// key present, matrices of the right sizes with finite values, positive
// focal lengths, R a rotation, a non-zero baseline, a sensible image size.
Expected<StereoCalibration> load_stereo_calibration(const std::string& path);

// Writes the calibration as OpenCV YAML (atomically: a failed write leaves no
// half-written file).
Status save_stereo_calibration(const std::string& path, const StereoCalibration& calib);

// The checks load_stereo_calibration applies, for calibrations built in code.
// `where` names the source in the messages (a file name, "calibration").
Status validate_stereo_calibration(const StereoCalibration& calib, const std::string& where);

}  // namespace nadir
