// The fast renderer of one view: the terrain by projected cells
// (terrain_raster.h), the cables and the robot tested only for the pixels
// inside their projected bounding boxes, shadows by ShadowCaster. Every
// pixel gets the reference ray caster's tests on the objects that can
// contain it, so the image is the reference's to rounding.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/sim/frames.h"
#include "engine/sim/pinhole.h"
#include "engine/sim/shadow_caster.h"
#include "engine/sim/terrain_raster.h"
#include "engine/sim/world.h"

namespace nadir::sim {

// Per-band working memory, reused across bands, views and calls (fresh
// pages cost more than the rendering of them).
struct RasterScratch {
  RayBand rays;
  TerrainRasterScratch terrain;
  std::vector<double> t_terrain, t_best;
  std::vector<std::uint8_t> kind;
  std::vector<int> index, segment;
  std::vector<Eigen::Vector3d> point, normal;
  std::vector<Eigen::Vector3f> albedo;
  std::vector<double> lambert;
  std::vector<int> on_terrain;  // pixels whose hit is the terrain's
  Terrain::SurfaceBatch surface;
  std::vector<cv::Vec3f> radiance, sum;
};

// Borrows a scratch from a process-wide pool for the lifetime of the lease.
class ScratchLease {
 public:
  ScratchLease();
  ~ScratchLease();
  ScratchLease(const ScratchLease&) = delete;
  ScratchLease& operator=(const ScratchLease&) = delete;
  RasterScratch& get() { return *scratch_; }

 private:
  std::unique_ptr<RasterScratch> scratch_;
};

class RasterView {
 public:
  // Keeps references to world and shadows.
  RasterView(const World& world, const ShadowCaster& shadows, const Pinhole& camera,
             const CameraPose& pose);

  // Linear radiance of rows [row0, row0 + rows) into out (rows * width).
  void radiance_rows(int row0, int rows, RasterScratch& scratch, cv::Vec3f* out) const;

 private:
  struct ScreenBox {  // pixels [c0, c1] x [r0, r1]; empty when c0 > c1
    int c0 = 0, c1 = -1, r0 = 0, r1 = -1;
  };
  struct SegmentBox {
    int cable, segment;
    ScreenBox box;
  };
  template <typename Points>
  ScreenBox project_box(const Points& corners) const;
  void cable_hits(RasterScratch& s) const;
  void robot_hits(RasterScratch& s) const;
  void surfaces(RasterScratch& s) const;

  const World& world_;
  const ShadowCaster& shadows_;
  Pinhole camera_;
  CameraPose pose_;
  Eigen::Vector3d sun_;
  std::vector<SegmentBox> segments_;  // cable segments seen, in cable then axis order
  ScreenBox robot_box_;
};

}  // namespace nadir::sim
