// Synthetic rectified stereo pairs built geometrically from fronto-parallel
// layers (planes, bars) at known depths, for the stereo tests and benchmark.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace nadir::testing {

// A textured surface: a smooth random pattern (Gaussian-blurred noise, so it
// can be sampled between pixels without aliasing), values 0..255.
class Texture {
 public:
  Texture(int width, int height, std::uint64_t seed, double blur_sigma_px = 1.2) {
    cv::RNG rng(seed);
    image_.create(height, width, CV_32F);
    rng.fill(image_, cv::RNG::UNIFORM, 0.0, 255.0);
    cv::GaussianBlur(image_, image_, cv::Size(), blur_sigma_px);
    cv::normalize(image_, image_, 20, 235, cv::NORM_MINMAX);
  }
  // Bilinear sample at (x, y) pixels, clamped at the borders.
  float at(double x, double y) const {
    x = std::clamp(x, 0.0, double(image_.cols - 1.001));
    y = std::clamp(y, 0.0, double(image_.rows - 1.001));
    const int x0 = int(x), y0 = int(y);
    const float fx = float(x - x0), fy = float(y - y0);
    const float* r0 = image_.ptr<float>(y0);
    const float* r1 = image_.ptr<float>(y0 + 1);
    return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) +
           fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
  }

 private:
  cv::Mat image_;
};

// One fronto-parallel layer: the pixels of the LEFT image it covers, its
// disparity (f*B/Z) and its brightness at a left-image pixel position.
struct Layer {
  double disparity_px = 0;
  double depth_m = 0;
  std::function<bool(double u, double v)> covers;      // in left-image coordinates
  std::function<float(double u, double v)> intensity;  // 0..255
};

struct StereoPair {
  cv::Mat left, right;  // CV_8UC1
  cv::Mat depth_m;      // CV_32F, true depth of every left pixel
};

// Renders the pair exactly: a left pixel shows the nearest layer covering it;
// a right pixel u' shows the nearest layer covering the left position
// u' + d_layer (the same surface point seen from the right camera). Layers
// are given in any order; `noise_sigma` adds seeded sensor noise (grey levels).
inline StereoPair render_layers(int width, int height, std::vector<Layer> layers,
                                double noise_sigma = 1.5, std::uint64_t seed = 7) {
  std::sort(layers.begin(), layers.end(),
            [](const Layer& a, const Layer& b) { return a.disparity_px > b.disparity_px; });
  StereoPair pair;
  cv::Mat left(height, width, CV_32F, cv::Scalar(0)), right(height, width, CV_32F, cv::Scalar(0));
  pair.depth_m.create(height, width, CV_32F);
  pair.depth_m.setTo(0);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      for (const Layer& layer : layers) {  // nearest first
        if (layer.covers(u, v)) {
          left.at<float>(v, u) = layer.intensity(u, v);
          pair.depth_m.at<float>(v, u) = float(layer.depth_m);
          break;
        }
      }
      for (const Layer& layer : layers) {
        const double ul = u + layer.disparity_px;
        if (layer.covers(ul, v)) {
          right.at<float>(v, u) = layer.intensity(ul, v);
          break;
        }
      }
    }
  }
  if (noise_sigma > 0) {
    cv::RNG rng(seed);
    cv::Mat noise(height, width, CV_32F);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, noise_sigma);
    left += noise;
    rng.fill(noise, cv::RNG::NORMAL, 0.0, noise_sigma);
    right += noise;
  }
  left.convertTo(pair.left, CV_8U);  // saturating
  right.convertTo(pair.right, CV_8U);
  return pair;
}

// A textured plane covering everything (the ground).
inline Layer textured_plane(double f_px, double baseline_m, double depth_m,
                            const Texture* texture) {
  Layer layer;
  layer.depth_m = depth_m;
  layer.disparity_px = f_px * baseline_m / depth_m;
  layer.covers = [](double, double) { return true; };
  // The texture is fixed to the surface: offset so left coordinates stay inside it.
  layer.intensity = [texture](double u, double v) { return texture->at(u + 8, v + 8); };
  return layer;
}

// A cylinder-like bar (a cable) of width_px, uniform along its length and
// shaded across it. horizontal = parallel to the baseline (image rows).
inline Layer shaded_bar(double f_px, double baseline_m, double depth_m, bool horizontal,
                        double center_px, double width_px) {
  Layer layer;
  layer.depth_m = depth_m;
  layer.disparity_px = f_px * baseline_m / depth_m;
  const double half = 0.5 * width_px;
  auto across = [horizontal](double u, double v) { return horizontal ? v : u; };
  layer.covers = [=](double u, double v) { return std::abs(across(u, v) - center_px) <= half; };
  layer.intensity = [=](double u, double v) {
    const double t = (across(u, v) - center_px) / half;            // -1..1 across the bar
    return float(60 + 150 * std::sqrt(std::max(0.0, 1 - t * t)));  // lit from the front
  };
  return layer;
}

}  // namespace nadir::testing
