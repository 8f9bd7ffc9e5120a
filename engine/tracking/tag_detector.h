// TagDetector: the AprilTag detector behind explicit, documented parameters,
// finding tags in a frame or in a region of interest of it.
#pragma once

#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "engine/common/expected.h"
#include "engine/tracking/tag_detection.h"

namespace nadir {

// The default family is tag36h11, chosen by measurement
// (tests/tracking/test_decode_threshold.cpp: rendered tags, blur sigma
// 0.6 px, noise 3 grey levels, no decimation). tagStandard41h12 decodes at a
// smaller detection edge (10 px against 12 px) but that edge is only 5 of its
// 9 cells, against 8 of 10 for tag36h11: the whole printed tag must span 18 px
// against 15 px, so for one printed size on the robot tag36h11 decodes ~20%
// farther away. Under heavy blur (sigma >= 2 px) the ranking flips and only
// tagStandard41h12 still decodes; pick it for shaky, slow-shutter cameras.
struct TagDetectorParams {
  // AprilTag family name (tag_family_names()). tag16h5 has a very high
  // false-positive rate; use it only with a fixed tag_id.
  std::string family = "tag36h11";
  // The robot's tag id; -1 reports every id of the family.
  int tag_id = -1;
  // Quads are searched on an image decimated by this factor (>= 1); decoding
  // still reads the full-resolution image. 2 is ~3x faster than 1 but misses
  // tags under ~2x the minimum size and costs corner accuracy (refine_edges
  // recovers most of it). 1 for full-resolution stills.
  float quad_decimate = 2.0f;
  // Gaussian blur (sigma, pixels of the decimated image) before segmentation;
  // 0.8 helps very noisy images, negative values sharpen. 0 = off.
  float quad_sigma = 0.0f;
  // Snap each quad's edges to the strongest nearby gradient of the full
  // image: cheap, and recommended whenever quad_decimate > 1.
  bool refine_edges = true;
  // Sharpening of the sampled bit image before decoding; helps tiny tags,
  // can hurt in low light. Library default 0.25.
  double decode_sharpening = 0.25;
  // Worker threads of the detector (>= 1).
  int threads = 2;
  // Bits the decoder may correct (0..3). More finds damaged tags but raises
  // false positives and memory (3 is very large for big families). With a
  // tag_id the detector decodes against that one code only: a quad can then
  // be that tag or nothing (a random quad passes with probability
  // 4 x 667 / 2^36 = 4e-8 at 2 bits of 36), and the decode table is built
  // in milliseconds instead of ~0.2 s.
  int max_hamming = 2;
  // Detections whose decision margin (grey levels) is below this are dropped.
  double min_decision_margin = 0.0;

  // Nadir's parameters for full-resolution stills (photos, captures):
  // no decimation, no edge refinement (its gradient search is tuned for
  // decimated quads and moves exact full-resolution corners), one thread per core.
  static TagDetectorParams for_stills(std::string family_name);
  // The AprilTag library's own defaults (apriltag_detector_create()), the
  // baseline of the benchmarks.
  static TagDetectorParams library_defaults(std::string family_name);
};

// Smallest edge between detection corners (pixels) at which the default
// family decoded reliably in the rendered-tag experiment; the default of
// `nadir-cli camera-sizing --min-px`.
inline constexpr double kMinDecodeDetectionEdgePx = 12.0;

class TagDetector {
 public:
  // Error for an unknown family or out-of-range parameters.
  static Expected<TagDetector> create(const TagDetectorParams& params);

  TagDetector(TagDetector&&) noexcept;
  TagDetector& operator=(TagDetector&&) noexcept;
  ~TagDetector();

  const TagDetectorParams& params() const;

  // One detection at a time per detector (it reuses its buffers and worker
  // pool); use one detector per thread.
  // Tags in a CV_8UC1 (grey), CV_8UC3 (BGR) or CV_8UC4 (BGRA) image, best
  // decision margin first. Error for an empty image or another type.
  Expected<std::vector<TagDetection>> detect(const cv::Mat& image);
  // Tags inside roi only (clipped to the image; empty when nothing of it is
  // left), with coordinates in the full image's frame.
  Expected<std::vector<TagDetection>> detect(const cv::Mat& image, const cv::Rect& roi);

 private:
  struct Impl;
  explicit TagDetector(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace nadir
