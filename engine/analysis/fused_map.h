// One terrain map from two captures of the same ground. The points of one
// view are moved into the other's camera frame and laid onto a canvas that
// extends that view's image (same focal length, same cell size) far enough
// to hold both, so the analysis of one capture (planes, traversability,
// site) runs on it unchanged. The rotated view fills what the first one
// lacks: the strip at the image's left edge that only one camera sees, the
// shadows behind cables and boxes, and the corners beyond its image.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/analysis/level_transform.h"
#include "engine/analysis/site_analysis.h"

namespace nadir {

struct FusedCloud {
  // Organised on the canvas; its image holds the points' colours (black
  // where there is none).
  PointCloud cloud;
  // Where the target's pixel (0, 0) lies on the canvas.
  int offset_col_px = 0, offset_row_px = 0;
  // The canvas's grid: the target grid's cells, and as many more of the
  // same size as the canvas adds on each side.
  int grid_rows = 0, grid_cols = 0;
  int target_points = 0;  // points taken from the target view
  int other_points = 0;   // points of the other view that filled a pixel
  bool fused = false;     // false: the target alone (no camera model to project with)
};

// Largest extension of the canvas on each side, in target images: a pose
// far off would otherwise ask for a canvas of any size.
inline constexpr double kMaxCanvasGrowth = 1.0;

// The target's points (those whose skip flag is 0; an empty skip keeps all)
// at their own pixels, then every kept point of `other` moved by
// other_to_target into the target's frame, projected with the target's
// pinhole model (target_grid must have has_camera) and placed where the
// target has no point; of two such points for one pixel the nearer the
// camera wins. A moved point is put on its pixel's ray at its own depth
// (within half a pixel of where it was), so the canvas is one pinhole view.
FusedCloud fuse_clouds(const PointCloud& target, const std::vector<std::uint8_t>& target_skip,
                       const PlaneGrid& target_grid, const PointCloud& other,
                       const std::vector<std::uint8_t>& other_skip,
                       const LevelTransform& other_to_target, const TerrainParams& terrain);

// The terrain analysis of a fused cloud: its planes on the canvas's grid,
// traversability and the site, keeping clear of `cables` (the cables both
// views detected, in the target's frame). No cable detection: a cable is
// found per view, where its stereo geometry holds; `cables` become the
// result's cable_grounds, and `cables` in the result stays empty.
SiteAnalysis analyze_fused_cloud(const FusedCloud& fused, const AnalysisParams& params,
                                 std::vector<CableGround> cables,
                                 AnalysisWorkspace* workspace = nullptr);

}  // namespace nadir
