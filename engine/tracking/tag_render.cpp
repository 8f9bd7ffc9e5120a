// Tag rendering: the bitmap is warped at `supersample` times the target
// resolution with nearest-neighbour sampling (the cells stay crisp), then
// averaged down, which gives exact partial coverage at the edges.
#include "engine/tracking/tag_render.h"

#include <apriltag/apriltag.h>
#include <apriltag/common/image_u8.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <opencv2/imgproc.hpp>

#include "engine/tracking/apriltag_family_handle.h"

namespace nadir {

Expected<cv::Mat> tag_bitmap(const std::string& family_name, int id) {
  auto family = detail::create_family(family_name);
  if (!family) return family.error();
  if (id < 0 || id >= static_cast<int>((*family)->ncodes))
    return Error{"tag id " + std::to_string(id) + " is not in " + family_name + " (0.." +
                 std::to_string((*family)->ncodes - 1) + ")"};
  image_u8_t* im = apriltag_to_image(family->get(), id);
  if (!im) return Error{"tag " + family_name + ":" + std::to_string(id) + ": cannot render"};
  cv::Mat bitmap(im->height, im->width, CV_8UC1);
  for (int r = 0; r < im->height; ++r)
    std::copy_n(im->buf + r * im->stride, im->width, bitmap.ptr<uint8_t>(r));
  // image_u8_destroy is not exported by Debian's libapriltag3; it is exactly
  // these two frees (image_u8_create callocs the struct and the buffer).
  std::free(im->buf);
  std::free(im);
  return bitmap;
}

Status draw_tag(cv::Mat& grey, const std::string& family_name, int id, const TagCorners& corners_px,
                const TagRenderStyle& style) {
  if (grey.empty() || grey.type() != CV_8UC1) return Error{"draw_tag: expected a CV_8UC1 image"};
  for (const cv::Point2d& p : corners_px)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return Error{"draw_tag: non-finite corner"};
  if (corner_polygon_area_px(corners_px) < 1e-6) return Error{"draw_tag: degenerate corners"};
  auto family = detail::create_family(family_name);
  if (!family) return family.error();
  auto bitmap = tag_bitmap(family_name, id);
  if (!bitmap) return bitmap.error();

  // Bitmap in "edge" coordinates: cell (r, c) covers [c, c+1) x [r, r+1). The
  // detection square starts `o` cells in; corners in the library's order.
  const double total = (*family)->total_width;
  const double border = (*family)->width_at_border;
  const double o = (total - border) / 2.0;
  const cv::Point2f src[4] = {{float(o), float(o + border)},
                              {float(o + border), float(o + border)},
                              {float(o + border), float(o)},
                              {float(o), float(o)}};
  cv::Point2f dst[4];
  for (int k = 0; k < 4; ++k) dst[k] = cv::Point2f(float(corners_px[k].x), float(corners_px[k].y));
  const cv::Matx33d image_from_bitmap = cv::getPerspectiveTransform(src, dst);

  // Bounding box of the whole bitmap in the image, clipped.
  std::vector<cv::Point2d> outline = {{0, 0}, {total, 0}, {total, total}, {0, total}}, mapped;
  cv::perspectiveTransform(outline, mapped, image_from_bitmap);
  double x_min = 1e18, y_min = 1e18, x_max = -1e18, y_max = -1e18;
  for (const cv::Point2d& p : mapped) {
    x_min = std::min(x_min, p.x), y_min = std::min(y_min, p.y);
    x_max = std::max(x_max, p.x), y_max = std::max(y_max, p.y);
  }
  const cv::Rect box = cv::Rect(cv::Point(int(std::floor(x_min)) - 1, int(std::floor(y_min)) - 1),
                                cv::Point(int(std::ceil(x_max)) + 2, int(std::ceil(y_max)) + 2)) &
                       cv::Rect(0, 0, grey.cols, grey.rows);
  if (box.empty()) return Ok{};

  int s = std::max(1, style.supersample);
  while (s > 1 && double(box.area()) * s * s > 32e6) --s;
  // Super-sampled pixel U (OpenCV centre convention) sits at image x =
  // box.x + (U + 0.5) / s; bitmap OpenCV coordinate = edge coordinate - 0.5.
  const cv::Matx33d super_from_image(s, 0, -box.x * s - 0.5, 0, s, -box.y * s - 0.5, 0, 0, 1);
  const cv::Matx33d edge_from_cv(1, 0, 0.5, 0, 1, 0.5, 0, 0, 1);
  const cv::Matx33d super_from_bitmap = super_from_image * image_from_bitmap * edge_from_cv;

  cv::Mat levels;
  bitmap->convertTo(levels, CV_32F, (style.white - style.black) / 255.0, style.black);
  const cv::Size super_size(box.width * s, box.height * s);
  cv::Mat tag_super, cover_super;
  cv::warpPerspective(levels, tag_super, super_from_bitmap, super_size, cv::INTER_NEAREST,
                      cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::warpPerspective(cv::Mat(levels.size(), CV_32F, cv::Scalar(1.0f)), cover_super,
                      super_from_bitmap, super_size, cv::INTER_NEAREST, cv::BORDER_CONSTANT,
                      cv::Scalar(0));
  cv::Mat tag_px, cover_px;
  cv::resize(tag_super, tag_px, box.size(), 0, 0, cv::INTER_AREA);
  cv::resize(cover_super, cover_px, box.size(), 0, 0, cv::INTER_AREA);

  cv::Mat target = grey(box);
  for (int r = 0; r < box.height; ++r) {
    uint8_t* out = target.ptr<uint8_t>(r);
    const float* t = tag_px.ptr<float>(r);
    const float* c = cover_px.ptr<float>(r);
    for (int col = 0; col < box.width; ++col)
      out[col] = cv::saturate_cast<uint8_t>(out[col] * (1.0f - c[col]) + t[col]);
  }
  return Ok{};
}

}  // namespace nadir
