// Builds synthetic clouds by casting one ray a pixel from a nadir camera.
#include "tests/support/synthetic_cloud.h"

#include <cmath>
#include <numbers>
#include <random>

namespace nadir::testing {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kBaselineM = 0.24;

// Distance from ground point (x, y) to the cable's axis line, in the ground
// plane.
double distance_to_cable_m(const SyntheticCable& c, double x, double y) {
  const double a = c.orientation_deg * kDegToRad;
  const double dx = x - c.center_x_m, dy = y - c.center_y_m;
  return std::abs(-std::sin(a) * dx + std::cos(a) * dy);
}

std::vector<std::uint8_t> hole_mask(const SyntheticScene& s, std::mt19937& rng) {
  std::vector<std::uint8_t> hole(std::size_t(s.width) * std::size_t(s.height), 0);
  const double target = s.hole_fraction * double(hole.size());
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  double removed = 0;
  while (removed < target) {
    const int ci = int(u01(rng) * s.height), cj = int(u01(rng) * s.width);
    const double r = s.hole_blob_px * (0.5 + u01(rng));
    const int ri = int(std::ceil(r));
    for (int i = std::max(0, ci - ri); i <= std::min(s.height - 1, ci + ri); ++i)
      for (int j = std::max(0, cj - ri); j <= std::min(s.width - 1, cj + ri); ++j) {
        if ((i - ci) * (i - ci) + (j - cj) * (j - cj) > r * r) continue;
        auto& h = hole[std::size_t(i) * std::size_t(s.width) + std::size_t(j)];
        if (!h) {
          h = 1;
          removed += 1;
        }
      }
  }
  return hole;
}

}  // namespace

PointCloud make_synthetic_cloud(const SyntheticScene& s) {
  std::mt19937 rng(s.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const double f_px = 0.5 * s.width / std::tan(0.5 * s.hfov_deg * kDegToRad);
  const double cx = 0.5 * (s.width - 1), cy = 0.5 * (s.height - 1);
  const std::vector<std::uint8_t> hole = hole_mask(s, rng);

  PointCloud cloud;
  cloud.width = s.width;
  cloud.height = s.height;
  cloud.time = "0";
  cloud.image.width = s.width;
  cloud.image.height = s.height;
  cloud.image.rgb.assign(std::size_t(s.width) * std::size_t(s.height) * 3, 0);
  cloud.points.reserve(hole.size());
  for (int i = 0; i < s.height; ++i) {
    for (int j = 0; j < s.width; ++j) {
      const double rx = (j - cx) / f_px, ry = (i - cy) / f_px;  // ray direction at z = 1
      // Ground: solve z = altitude - h(z*rx, z*ry) by fixed-point iteration.
      double z = s.altitude_m;
      for (int k = 0; k < 8; ++k) z = s.altitude_m - s.ground_height_m(z * rx, z * ry);
      bool cable_hidden = false;
      std::uint8_t grey = std::uint8_t(96 + 64 * ((i / 4 + j / 4) % 2));
      for (const SyntheticCable& c : s.cables) {
        const double ground = s.ground_height_m(c.center_x_m, c.center_y_m);
        const double zc = s.altitude_m - ground - c.height_m - 0.5 * c.diameter_m;
        if (zc >= z) continue;  // behind what is already visible
        if (distance_to_cable_m(c, zc * rx, zc * ry) > 0.5 * c.diameter_m) continue;
        z = zc;
        grey = 30;
        cable_hidden = c.invisible;
      }
      const std::size_t pix = std::size_t(i) * std::size_t(s.width) + std::size_t(j);
      for (int ch = 0; ch < 3; ++ch) cloud.image.rgb[pix * 3 + std::size_t(ch)] = grey;
      if (hole[pix] || cable_hidden) continue;
      const double zn = z + s.z_noise_m * noise(rng);
      CloudPoint p;
      p.z_m = float(zn);
      p.x_m = float(zn * rx);
      p.y_m = float(zn * ry);
      p.disparity_px = float(f_px * kBaselineM / zn);
      p.row = std::uint16_t(i);
      p.col = std::uint16_t(j);
      p.r = p.g = p.b = grey;
      cloud.points.push_back(p);
    }
  }
  return cloud;
}

std::function<double(double, double)> flat_ground() {
  return [](double, double) { return 0.0; };
}

std::function<double(double, double)> tilted_ground(double slope_deg) {
  const double t = std::tan(slope_deg * kDegToRad);
  return [t](double x, double) { return t * x; };
}

std::function<double(double, double)> platform(double x0, double y0, double x1, double y1,
                                                double height_m) {
  return [=](double x, double y) { return (x >= x0 && x <= x1 && y >= y0 && y <= y1) ? height_m : 0.0; };
}

std::function<double(double, double)> trench(double x0, double x1, double depth_m) {
  return [=](double x, double) { return (x >= x0 && x <= x1) ? -depth_m : 0.0; };
}

}  // namespace nadir::testing
