// Synthetic nadir-camera frames for tests and benchmarks: a textured ground,
// one rendered tag, a slight blur and sensor noise, all seeded.
#pragma once

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "engine/tracking/tag_render.h"

namespace nadir::testing {

// Smooth mid-grey texture (values ~70..190): something for the quad finder
// to reject, unlike a flat background.
inline cv::Mat textured_background(cv::Size size, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat coarse(std::max(2, size.height / 8), std::max(2, size.width / 8), CV_8UC1);
  rng.fill(coarse, cv::RNG::UNIFORM, 70, 190);
  cv::Mat out;
  cv::resize(coarse, out, size, 0, 0, cv::INTER_CUBIC);
  return out;
}

// Corners (library order) of a square tag with detection edge edge_px,
// centred at centre_px, rotated by angle_deg (clockwise on screen).
inline TagCorners square_tag_corners(cv::Point2d centre_px, double edge_px, double angle_deg) {
  const double a = angle_deg * CV_PI / 180.0, h = edge_px / 2.0;
  const cv::Point2d local[4] = {{-h, h}, {h, h}, {h, -h}, {-h, -h}};
  TagCorners c;
  for (int k = 0; k < 4; ++k)
    c[k] = centre_px + cv::Point2d(local[k].x * std::cos(a) - local[k].y * std::sin(a),
                                   local[k].x * std::sin(a) + local[k].y * std::cos(a));
  return c;
}

struct FrameNoise {
  double blur_sigma_px = 0.6;  // optics + motion, Gaussian
  double noise_sigma = 3.0;    // grey levels
};

// Draws the tag, then blurs and adds noise to the whole frame.
inline cv::Mat finish_frame(cv::Mat grey, const FrameNoise& noise, uint64_t seed) {
  if (noise.blur_sigma_px > 0) cv::GaussianBlur(grey, grey, cv::Size(), noise.blur_sigma_px);
  if (noise.noise_sigma > 0) {
    cv::Mat n(grey.size(), CV_16SC1);
    cv::RNG rng(seed ^ 0x9e3779b97f4a7c15ull);
    rng.fill(n, cv::RNG::NORMAL, 0, noise.noise_sigma);
    cv::Mat g16;
    grey.convertTo(g16, CV_16SC1);
    g16 += n;
    g16.convertTo(grey, CV_8UC1);
  }
  return grey;
}

inline cv::Mat tag_frame(cv::Size size, const std::string& family, int id,
                         const TagCorners& corners_px, const FrameNoise& noise, uint64_t seed) {
  cv::Mat grey = textured_background(size, seed);
  (void)draw_tag(grey, family, id, corners_px);
  return finish_frame(grey, noise, seed);
}

}  // namespace nadir::testing
