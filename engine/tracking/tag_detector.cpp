// TagDetector over apriltag_detector_t: parameter checks, image conversion,
// ROI cropping and the translation of the library's detections.
#include "engine/tracking/tag_detector.h"

#include <apriltag/apriltag.h>
#include <apriltag/common/zarray.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>

#include "engine/tracking/apriltag_family_handle.h"

namespace nadir {

struct TagDetector::Impl {
  TagDetectorParams params;
  detail::FamilyHandle family;
  apriltag_detector_t* detector = nullptr;
  cv::Mat grey;  // conversion buffer, reused between frames
  // With a tag_id the family's code table is swapped for this one code
  // (the library's own table is put back before the family is destroyed).
  std::uint64_t single_code = 0;
  std::uint64_t* library_codes = nullptr;
  std::uint32_t library_ncodes = 0;

  ~Impl() {
    if (detector) apriltag_detector_destroy(detector);
    if (library_codes) {
      family->codes = library_codes;
      family->ncodes = library_ncodes;
    }
  }
};

TagDetectorParams TagDetectorParams::for_stills(std::string family_name) {
  TagDetectorParams p;
  p.family = std::move(family_name);
  p.quad_decimate = 1.0f;
  p.refine_edges = false;
  return p;
}

TagDetectorParams TagDetectorParams::library_defaults(std::string family_name) {
  TagDetectorParams p;
  p.family = std::move(family_name);
  p.quad_decimate = 2.0f;
  p.quad_sigma = 0.0f;
  p.refine_edges = true;
  p.decode_sharpening = 0.25;
  p.threads = 1;
  p.max_hamming = 2;  // the library decodes every id of the family
  return p;
}

Expected<TagDetector> TagDetector::create(const TagDetectorParams& params) {
  if (!(params.quad_decimate >= 1.0f) || params.quad_decimate > 16.0f)
    return Error{"tag detector: quad_decimate must be in [1, 16], got " +
                 std::to_string(params.quad_decimate)};
  if (!std::isfinite(params.quad_sigma) || std::abs(params.quad_sigma) > 10.0f)
    return Error{"tag detector: quad_sigma must be in [-10, 10], got " +
                 std::to_string(params.quad_sigma)};
  if (!std::isfinite(params.decode_sharpening) || params.decode_sharpening < 0.0)
    return Error{"tag detector: decode_sharpening must be >= 0"};
  if (params.threads < 1 || params.threads > 64)
    return Error{"tag detector: threads must be in [1, 64], got " + std::to_string(params.threads)};
  if (params.max_hamming < 0 || params.max_hamming > 3)
    return Error{"tag detector: max_hamming must be in [0, 3], got " +
                 std::to_string(params.max_hamming)};
  auto family = detail::create_family(params.family);
  if (!family) return family.error();
  if (params.tag_id < -1 || params.tag_id >= static_cast<int>((*family)->ncodes))
    return Error{"tag detector: tag id " + std::to_string(params.tag_id) + " is not in " +
                 params.family + " (0.." + std::to_string((*family)->ncodes - 1) + ")"};

  auto impl = std::make_unique<Impl>();
  impl->params = params;
  impl->family = std::move(*family);
  apriltag_family_t* f = impl->family.get();
  if (params.tag_id >= 0) {
    impl->single_code = f->codes[params.tag_id];
    impl->library_codes = f->codes;
    impl->library_ncodes = f->ncodes;
    f->codes = &impl->single_code;
    f->ncodes = 1;
  }
  impl->detector = apriltag_detector_create();
  if (!impl->detector) return Error{"tag detector: the AprilTag library could not create one"};
  apriltag_detector_add_family_bits(impl->detector, f, params.max_hamming);
  impl->detector->quad_decimate = params.quad_decimate;
  impl->detector->quad_sigma = params.quad_sigma;
  impl->detector->refine_edges = params.refine_edges;
  impl->detector->decode_sharpening = params.decode_sharpening;
  impl->detector->nthreads = params.threads;
  return TagDetector(std::move(impl));
}

TagDetector::TagDetector(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TagDetector::TagDetector(TagDetector&&) noexcept = default;
TagDetector& TagDetector::operator=(TagDetector&&) noexcept = default;
TagDetector::~TagDetector() = default;

const TagDetectorParams& TagDetector::params() const { return impl_->params; }

Expected<std::vector<TagDetection>> TagDetector::detect(const cv::Mat& image) {
  return detect(image, cv::Rect(0, 0, image.cols, image.rows));
}

Expected<std::vector<TagDetection>> TagDetector::detect(const cv::Mat& image, const cv::Rect& roi) {
  if (image.empty()) return Error{"tag detector: empty image"};
  if (image.depth() != CV_8U ||
      (image.channels() != 1 && image.channels() != 3 && image.channels() != 4))
    return Error{"tag detector: expected an 8-bit grey, BGR or BGRA image, got type " +
                 std::to_string(image.type())};
  const cv::Rect region = roi & cv::Rect(0, 0, image.cols, image.rows);
  std::vector<TagDetection> out;
  // The detector needs room for at least a minimal quad.
  if (region.width < 8 || region.height < 8) return out;

  const cv::Mat view = image(region);
  const cv::Mat* grey = &view;
  if (image.channels() == 3) {
    cv::cvtColor(view, impl_->grey, cv::COLOR_BGR2GRAY);
    grey = &impl_->grey;
  } else if (image.channels() == 4) {
    cv::cvtColor(view, impl_->grey, cv::COLOR_BGRA2GRAY);
    grey = &impl_->grey;
  } else if (impl_->params.quad_decimate <= 1.0f && impl_->params.quad_sigma != 0.0f) {
    // Without decimation the library blurs its input in place: never the caller's pixels.
    view.copyTo(impl_->grey);
    grey = &impl_->grey;
  }

  image_u8_t im{grey->cols, grey->rows, static_cast<int32_t>(grey->step[0]),
                const_cast<uint8_t*>(grey->ptr<uint8_t>(0))};
  zarray_t* found = apriltag_detector_detect(impl_->detector, &im);
  if (!found) return Error{"tag detector: the AprilTag library failed on a frame"};
  const double dx = region.x;
  const double dy = region.y;
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(found, i, &det);
    if (det->decision_margin < impl_->params.min_decision_margin) continue;
    TagDetection d;
    // With a tag_id the family holds that one code, reported as index 0.
    d.id = impl_->params.tag_id >= 0 ? impl_->params.tag_id : det->id;
    d.hamming = det->hamming;
    d.decision_margin = det->decision_margin;
    d.center_px = {det->c[0] + dx, det->c[1] + dy};
    for (int k = 0; k < 4; ++k) d.corners_px[k] = {det->p[k][0] + dx, det->p[k][1] + dy};
    d.area_px = corner_polygon_area_px(d.corners_px);
    out.push_back(d);
  }
  apriltag_detections_destroy(found);
  std::stable_sort(out.begin(), out.end(), [](const TagDetection& a, const TagDetection& b) {
    return a.decision_margin > b.decision_margin;
  });
  return out;
}

}  // namespace nadir
