// Synthetic organised point clouds for tests and benchmarks: a nadir pinhole
// camera over a height field, with optional elevated cables, holes and noise.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "engine/cloud/point_cloud.h"

namespace nadir::testing {

// A straight elevated (or ground-lying) cable, in the ground plane's
// coordinates: X right, Y down the image (same axes as the camera's x/y).
struct SyntheticCable {
  double center_x_m = 0;
  double center_y_m = 0;
  // Direction in the image: from the +column axis towards the +row axis,
  // degrees (0 = parallel to image rows = the stereo baseline).
  double orientation_deg = 90;
  double height_m = 0.35;  // above the ground under it; 0 = lying on it
  double diameter_m = 0.016;
  // Stereo cannot see it: its pixels become holes instead of points.
  bool invisible = false;
};

struct SyntheticScene {
  int width = 640;
  int height = 480;
  double hfov_deg = 50;
  double altitude_m = 1.5;  // camera above the ground datum (height 0)
  // Ground height above the datum (m) at ground position (x, y) in metres.
  std::function<double(double x_m, double y_m)> ground_height_m = [](double, double) {
    return 0.0;
  };
  std::vector<SyntheticCable> cables;
  double z_noise_m = 0.0;      // standard deviation of Gaussian depth noise
  double hole_fraction = 0.0;  // fraction of pixels removed, in blobs
  double hole_blob_px = 6;     // typical blob radius
  std::uint32_t seed = 1;
};

// Builds the cloud: one point a pixel (minus holes), z = distance along the
// optical axis, disparity from a 0.24 m baseline, grey texture in the image.
PointCloud make_synthetic_cloud(const SyntheticScene& scene);

// Common terrains.
std::function<double(double, double)> flat_ground();
std::function<double(double, double)> tilted_ground(double slope_deg);  // rises towards +x
// A raised rectangular platform (like the thesis' pallet) on flat ground.
std::function<double(double, double)> platform(double x0_m, double y0_m, double x1_m,
                                                double y1_m, double height_m);
// A trench (ditch) along y, between x0 and x1, depth_m deep.
std::function<double(double, double)> trench(double x0_m, double x1_m, double depth_m);

}  // namespace nadir::testing
