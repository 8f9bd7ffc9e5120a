// Synthetic nadir view: the ground is drawn once; each frame redraws only the
// patch the robot's top covers over the exposure, per sub-frame, and averages.
#include "engine/tracking/synthetic_nadir_view.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "engine/tracking/tag_render.h"

namespace nadir {
namespace {

constexpr double kDeg = CV_PI / 180.0;

// Mid-grey clutter at two scales (values ~60..200) with baked-in noise: what
// the quad finder and the appearance search must reject.
cv::Mat ground_texture(cv::Size size, std::uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat coarse(std::max(2, size.height / 24), std::max(2, size.width / 24), CV_8UC1);
  rng.fill(coarse, cv::RNG::UNIFORM, 70, 190);
  cv::Mat fine(std::max(2, size.height / 5), std::max(2, size.width / 5), CV_8UC1);
  rng.fill(fine, cv::RNG::UNIFORM, -25, 25);
  cv::Mat a, b, out;
  cv::resize(coarse, a, size, 0, 0, cv::INTER_CUBIC);
  cv::resize(fine, b, size, 0, 0, cv::INTER_LINEAR);
  a.convertTo(a, CV_16SC1);
  b.convertTo(b, CV_16SC1);
  cv::Mat sum = a + b;
  sum.convertTo(out, CV_8UC1);
  return out;
}

}  // namespace

SyntheticNadirView::SyntheticNadirView(SyntheticNadirScene scene, cv::Mat ground)
    : scene_(std::move(scene)), ground_(std::move(ground)) {}

Expected<SyntheticNadirView> SyntheticNadirView::create(const SyntheticNadirScene& scene) {
  Status valid = validate(scene.camera);
  if (!valid) return valid.error();
  if (!(scene.tag_size_m > 0)) return Error{"synthetic view: tag size must be positive"};
  // Fails early on an unknown family or id.
  auto bitmap = tag_bitmap(scene.family, scene.tag_id);
  if (!bitmap) return bitmap.error();
  return SyntheticNadirView(scene,
                            ground_texture({scene.camera.width, scene.camera.height}, scene.seed));
}

std::vector<cv::Point2d> SyntheticNadirView::project_square(const TagPlacement& tag,
                                                            const CameraTilt& tilt,
                                                            double edge_m) const {
  const double h = edge_m / 2, a = tag.rotation_deg * kDeg;
  const double ax = tilt.about_x_deg * kDeg, ay = tilt.about_y_deg * kDeg;
  const cv::Matx33d rx(1, 0, 0, 0, std::cos(ax), -std::sin(ax), 0, std::sin(ax), std::cos(ax));
  const cv::Matx33d ry(std::cos(ay), 0, std::sin(ay), 0, 1, 0, -std::sin(ay), 0, std::cos(ay));
  const cv::Matx33d camera_from_level = (ry * rx).t();
  const CameraIntrinsics& k = scene_.camera;
  // Library order in the tag's frame: bottom-left, bottom-right, top-right, top-left.
  const double local[4][2] = {{-h, h}, {h, h}, {h, -h}, {-h, -h}};
  std::vector<cv::Point2d> out;
  for (const auto& l : local) {
    const cv::Vec3d p(tag.x_m + l[0] * std::cos(a) - l[1] * std::sin(a),
                      tag.y_m + l[0] * std::sin(a) + l[1] * std::cos(a), tag.depth_m);
    const cv::Vec3d c = camera_from_level * p;
    out.emplace_back(k.cx + k.fx * c[0] / c[2], k.cy + k.fy * c[1] / c[2]);
  }
  return out;
}

TagCorners SyntheticNadirView::project_tag(const TagPlacement& tag, const CameraTilt& tilt) const {
  const auto p = project_square(tag, tilt, scene_.tag_size_m);
  return {p[0], p[1], p[2], p[3]};
}

cv::Mat SyntheticNadirView::render(const TagPlacement& tag,
                                   const std::vector<CameraTilt>& subframes,
                                   std::uint32_t frame_index, cv::Rect region) const {
  const cv::Rect frame(0, 0, ground_.cols, ground_.rows);
  if (region.area() == 0) region = frame;
  region &= frame;
  cv::Mat out = ground_(region).clone();
  if (region.area() == 0) return out;
  const std::vector<CameraTilt> tilts = subframes.empty() ? std::vector<CameraTilt>{{}} : subframes;
  // The patch every sub-frame's robot top (or tag ring) falls in, plus blur room.
  const auto info_edge = std::max(scene_.robot_top_m, scene_.tag_size_m * 1.3);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const CameraTilt& t : tilts)
    for (const cv::Point2d& p : project_square(tag, t, info_edge * 1.45)) {  // rotated-square bound
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
      y1 = std::max(y1, p.y);
    }
  const int m = 3 + int(std::ceil(3 * scene_.optics_blur_sigma_px));
  cv::Rect patch(int(std::floor(x0)) - m, int(std::floor(y0)) - m, int(std::ceil(x1 - x0)) + 2 * m,
                 int(std::ceil(y1 - y0)) + 2 * m);
  patch &= frame;
  if (patch.area() == 0) return out;
  cv::Mat acc = cv::Mat::zeros(patch.size(), CV_32FC1), layer, layer_f;
  const cv::Point2d origin(patch.x, patch.y);
  for (const CameraTilt& t : tilts) {
    layer = ground_(patch).clone();
    if (scene_.robot_top_m > 0) {
      // Anti-aliased fill: 4 fractional bits; the frame's corner origin vs
      // OpenCV's pixel centres: -0.5 px.
      const auto top = project_square(tag, t, scene_.robot_top_m);
      std::vector<cv::Point> poly;
      for (const cv::Point2d& p : top)
        poly.emplace_back(int(std::lround((p.x - origin.x - 0.5) * 16)),
                          int(std::lround((p.y - origin.y - 0.5) * 16)));
      cv::fillConvexPoly(layer, poly, cv::Scalar(scene_.robot_top_grey), cv::LINE_AA, 4);
    }
    TagCorners c = project_tag(tag, t);
    for (cv::Point2d& p : c) p -= origin;
    (void)draw_tag(layer, scene_.family, scene_.tag_id, c);
    layer.convertTo(layer_f, CV_32FC1);
    acc += layer_f;
  }
  acc *= 1.0 / double(tilts.size());
  if (scene_.optics_blur_sigma_px > 0)
    cv::GaussianBlur(acc, acc, cv::Size(), scene_.optics_blur_sigma_px);
  if (scene_.noise_sigma > 0) {
    cv::Mat noise(acc.size(), CV_32FC1);
    cv::RNG rng(scene_.seed * 0x9e3779b97f4a7c15ull + frame_index + 1);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, scene_.noise_sigma);
    acc += noise;
  }
  cv::Mat patch8;
  acc.convertTo(patch8, CV_8UC1);
  const cv::Rect inter = patch & region;
  if (inter.area() > 0) patch8(inter - patch.tl()).copyTo(out(inter - region.tl()));
  return out;
}

}  // namespace nadir
