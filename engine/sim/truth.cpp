// Cable ground truth by projecting densely sampled cable axes.
#include "engine/sim/truth.h"

#include <limits>

namespace nadir::sim {

std::vector<CableTruth> cable_truth(const World& world, const Pinhole& camera,
                                    const CameraPose& pose) {
  std::vector<CableTruth> out;
  const Eigen::Vector2d centre(camera.cx_px, camera.cy_px);
  for (size_t k = 0; k < world.cables.size(); ++k) {
    const Cable& cable = world.cables[k];
    CableTruth t;
    t.index = int(k);
    t.elevated = cable.elevated();
    t.bearing_deg = cable.spec().bearing_deg;
    const auto& axis = cable.axis();
    double best_inside = std::numeric_limits<double>::infinity(), best_any = best_inside;
    Eigen::Vector3d best_point = axis.front(), best_tangent = axis.back() - axis.front();
    bool have_prev = false;
    Eigen::Vector2d prev_px = Eigen::Vector2d::Zero();
    const int sub = 8;
    for (size_t s = 0; s + 1 < axis.size(); ++s) {
      const Eigen::Vector3d tangent = axis[s + 1] - axis[s];
      for (int q = 0; q < sub; ++q) {
        const Eigen::Vector3d p = axis[s] + tangent * (double(q) / sub);
        const Eigen::Vector3d pc = world_to_camera(pose, p);
        if (pc.z() < 1e-3) {
          have_prev = false;
          continue;
        }
        const Eigen::Vector2d px = camera.project(pc);
        const bool in = camera.inside(px);
        const double d = (px - centre).norm();
        if (in) {
          t.inside = true;
          if (have_prev) t.visible_length_px += (px - prev_px).norm();
          prev_px = px;
          have_prev = true;
        } else {
          have_prev = false;
        }
        // Prefer points inside the image; fall back to any point.
        if ((in && d < best_inside) ||
            (best_inside == std::numeric_limits<double>::infinity() && d < best_any)) {
          if (in) best_inside = d;
          best_any = std::min(best_any, d);
          best_point = p;
          best_tangent = tangent;
          t.nearest_px = px;
          t.distance_m = pc.z();
        }
      }
    }
    t.orientation_deg = image_orientation_deg(pose, best_point, best_tangent.normalized());
    out.push_back(t);
  }
  return out;
}

}  // namespace nadir::sim
