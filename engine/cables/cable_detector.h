// Cable detection on one point cloud: height image from z (occlusion holes
// filled as ground), Sobel edges, Hough lines, a ridge-shape check, and a
// vote rule for a primary and up to CableParams::max_cables - 1 more cables.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/cables/cable_params.h"
#include "engine/cloud/point_cloud.h"

namespace nadir {

// The strongest cable of a view is the primary (red); every further one, up
// to CableParams::max_cables in all, is a secondary (purple).
enum class CableClass { Primary, Secondary };

struct PixelRC {
  std::uint16_t row, col;
};

struct Cable {
  // Direction in the image from the +col axis toward the +row axis, [0, 180);
  // 0 = parallel to image rows = the stereo baseline.
  double orientation_deg = 0;
  // The cable's centre line (midway between its two edges):
  // rho_px = col * cos(theta) + row * sin(theta), theta_deg in [0, 360),
  // rho_px >= 0, origin at pixel (row 0, col 0).
  double theta_deg = 0;
  double rho_px = 0;
  int votes = 0;  // of its strongest edge line, in thesis units (see CableParams)
  CableClass cls = CableClass::Primary;
  std::vector<PixelRC> pixels;  // edge pixels of both its edges, for drawing
};

// What the vote rules made of one examined Hough peak (for the experiments'
// diagnosis of a missed cable; not used by the analysis).
enum class CandidateVerdict {
  Cable,        // reported
  NotRidge,     // no partner edge: a step, not a thin raised ridge
  BelowRatio,   // too few votes against the best cable's
  NotDistinct,  // too close to a reported cable in rho and orientation
};

struct CableCandidate {
  double orientation_deg = 0;  // as Cable::orientation_deg
  double rho_px = 0;           // signed, of this edge line (normal angle in [0, 180))
  int votes = 0;
  double pair_fraction = 0;  // partner edge votes / own votes (0 when not checked)
  CandidateVerdict verdict = CandidateVerdict::BelowRatio;
};

struct CableDetection {
  std::vector<Cable> cables;               // primary first, then at most one secondary
  std::vector<CableCandidate> candidates;  // examined peaks, strongest first
  int edge_pixels = 0;                     // pixels above the Sobel threshold
  int hole_pixels = 0;                     // pixels without a valid point
  int rejected_lines = 0;                  // strong straight edges that are not cable-shaped
  double best_votes = 0;                   // votes the ratio rules are relative to
  double elapsed_ms = 0;
};

// The detector's scratch memory (depth image, edge lists, accumulator rows),
// kept between calls by its owner so that a capture does not pay for fresh
// pages (an AnalysisWorkspace holds one). One detection at a time.
class CableScratch {
 public:
  CableScratch();
  CableScratch(CableScratch&&) noexcept;
  CableScratch& operator=(CableScratch&&) noexcept;
  ~CableScratch();
  struct Buffers;  // defined in cable_detector.cpp

 private:
  friend CableDetection detect_cables(const PointCloud&, const CableParams&, CableScratch&);
  std::unique_ptr<Buffers> buffers_;
};

// Never throws; an empty cloud or one made of holes gives no cable. Holes are
// never edges by themselves: a pixel is an edge only if its whole 3x3 Sobel
// window has depth, and a hole has depth only when it is an occlusion-shaped
// run along a row, filled from its farther bound (see CableParams). The same
// result with any scratch.
CableDetection detect_cables(const PointCloud& cloud, const CableParams& params,
                             CableScratch& scratch);
CableDetection detect_cables(const PointCloud& cloud, const CableParams& params);

}  // namespace nadir
