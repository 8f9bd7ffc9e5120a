// Ideal pinhole intrinsics used by the simulator's cameras (no distortion,
// square pixels), matching make_ideal_stereo_rig's conventions.
#pragma once

#include <Eigen/Core>

namespace nadir::sim {

struct Pinhole {
  int width_px = 640;
  int height_px = 480;
  double f_px = 0;   // focal length, pixels (fx = fy)
  double cx_px = 0;  // principal point, OpenCV pixel-centre convention
  double cy_px = 0;

  // Camera-frame direction (not normalised, z = 1) through pixel (col, row).
  Eigen::Vector3d ray(double col, double row) const {
    return Eigen::Vector3d((col - cx_px) / f_px, (row - cy_px) / f_px, 1.0);
  }
  // Pixel of a camera-frame point (z > 0).
  Eigen::Vector2d project(const Eigen::Vector3d& p) const {
    return Eigen::Vector2d(cx_px + f_px * p.x() / p.z(), cy_px + f_px * p.y() / p.z());
  }
  bool inside(const Eigen::Vector2d& px) const {
    return px.x() >= -0.5 && px.y() >= -0.5 && px.x() < width_px - 0.5 && px.y() < height_px - 0.5;
  }
};

// f_px = (width/2) / tan(hfov/2), principal point ((w-1)/2, (h-1)/2).
Pinhole pinhole_from_hfov(int width_px, int height_px, double hfov_deg);

}  // namespace nadir::sim
