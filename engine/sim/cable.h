// Utility cables of the simulated world: dark cylinders along a sagging curve
// between two anchors, or draped on the ground (height 0).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace nadir::sim {

class Terrain;

struct CableSpec {
  Eigen::Vector2d center_m{0, 0};  // a point the cable passes over (midspan)
  double bearing_deg = 0;          // compass direction of the cable line
  double height_m =
      1.0;              // axis height above the ground under center_m at midspan; 0 = on the ground
  double sag_m = 0.03;  // how far midspan hangs below the anchors
  double length_m = 8.0;  // anchor to anchor, horizontally
  double diameter_m = 0.016;
  Eigen::Vector3f albedo{0.06f, 0.06f, 0.07f};  // uniform along the cable, no texture
};

// A cable as a polyline of axis points with a radius; rays intersect the
// swept capsules of its segments (a smooth tube).
class Cable {
 public:
  static Cable build(const CableSpec& spec, const Terrain& terrain);

  bool intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_max,
                 double* t_hit, Eigen::Vector3d* normal) const;

  // Outward surface normal at a point p on segment k's capsule (the
  // normal intersect() reports for a hit there).
  Eigen::Vector3d normal_at(int segment, const Eigen::Vector3d& p) const;

  const CableSpec& spec() const { return spec_; }
  const std::vector<Eigen::Vector3d>& axis() const { return axis_; }
  double radius_m() const { return radius_; }
  bool elevated() const { return spec_.height_m > 0; }

 private:
  CableSpec spec_;
  std::vector<Eigen::Vector3d> axis_;
  double radius_ = 0.008;
  // Bounding capsule over each run of kGroup segments, for fast rejection.
  struct Group {
    Eigen::Vector3d a, b;
    double radius;
    int first, last;  // segment indices [first, last)
  };
  Group whole_;
  std::vector<Group> groups_;
};

// Ray / capsule (segment a-b, radius r): nearest t in (0, t_max], or false.
bool intersect_capsule(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b, double r, double t_max, double* t_hit);

}  // namespace nadir::sim
