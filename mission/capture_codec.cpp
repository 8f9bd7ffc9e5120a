// Capture records: PNG images, a binary little-endian PLY cloud, the
// analysis as `nadir-cli analyze --json` writes it; and the way back.
#include "mission/capture_codec.h"

#include <nlohmann/json.hpp>
#include <string_view>

#include "engine/analysis/analysis_json.h"
#include "engine/cloud/ply_format.h"
#include "engine/image/image_io.h"
#include "mission/clock.h"

namespace nadir {
namespace {

std::vector<std::uint8_t> png_of(const cv::Mat& image) {
  if (image.empty()) return {};
  auto png = encode_png(image);
  return png ? std::move(*png) : std::vector<std::uint8_t>{};
}

cv::Mat image_of(const std::vector<std::uint8_t>& png, const std::string& what) {
  if (png.empty()) return {};
  auto decoded = decode_image(png, ImageColor::Bgr, what);
  return decoded ? decoded->image : cv::Mat();
}

// The archived cloud (PLY) holds colours only where stereo matched; the
// views draw the whole reference image, as the operator saw it, so it comes
// from the archived left image.
void fill_reference_image(PointCloud& cloud, const cv::Mat& left_bgr) {
  if (left_bgr.empty() || left_bgr.type() != CV_8UC3 || left_bgr.cols != cloud.width ||
      left_bgr.rows != cloud.height)
    return;
  cloud.image.width = cloud.width;
  cloud.image.height = cloud.height;
  cloud.image.rgb.resize(std::size_t(cloud.width) * std::size_t(cloud.height) * 3);
  std::uint8_t* out = cloud.image.rgb.data();
  for (int i = 0; i < left_bgr.rows; ++i)
    for (const cv::Vec3b& p : cv::Mat_<cv::Vec3b>(left_bgr.row(i))) {
      *out++ = p[2];
      *out++ = p[1];
      *out++ = p[0];
    }
}

std::string site_text(bool found, int row, int col) {
  return found ? "cell (" + std::to_string(row) + ", " + std::to_string(col) + ")" : "no site";
}

// Where the stored summary and the re-analysis disagree. An analysis made
// by another version of analyze_cloud may differ by design, not by fault.
void compare_with_stored(const SiteAnalysis& now, const nlohmann::json& stored,
                         const std::string& what, std::vector<std::string>& problems) {
  if (stored.value("analysis_version", 1) != kAnalysisVersion) return;
  const std::size_t stored_cables =
      stored.contains("cables") && stored["cables"].is_array() ? stored["cables"].size() : 0;
  if (stored_cables != now.cables.cables.size())
    problems.push_back(what + ": re-analysis finds " + std::to_string(now.cables.cables.size()) +
                       " cable(s), the archive " + std::to_string(stored_cables));
  const nlohmann::json site = stored.value("site", nlohmann::json::object());
  const bool found = site.value("found", false);
  const int row = site.value("row", -1), col = site.value("col", -1);
  if (found != now.site.found || (found && (row != now.site.row || col != now.site.col)))
    problems.push_back(what + ": re-analysis recommends " +
                       site_text(now.site.found, now.site.row, now.site.col) + ", the archive " +
                       site_text(found, row, col));
}

}  // namespace

EncodedCapture encode_capture(const CaptureOutcome& o, const AnalysisParams& params) {
  const StereoCapture& c = o.capture;
  EncodedCapture e;
  e.capture = {o.capture_index,
               o.t_s,
               wall_time_utc_now(),
               c.pose,
               c.reference_camera_right_m,
               png_of(c.left_bgr),
               png_of(c.right_bgr),
               {}};
  const std::string ply = format_ply_cloud(c.cloud, PlyEncoding::BinaryLittleEndian);
  e.capture.cloud_blob.assign(ply.begin(), ply.end());
  e.analysis = encode_analysis(o, params, "stereo");
  return e;
}

AnalysisRecord encode_analysis(const CaptureOutcome& o, const AnalysisParams& params,
                               const std::string& source) {
  const std::string name = o.capture_index == kFusedCaptureIndex
                               ? "fused map"
                               : "capture " + std::to_string(o.capture_index);
  nlohmann::json result =
      site_analysis_to_json(o.analysis, o.capture.cloud, {name, source}, params);
  result["analysis_version"] = kAnalysisVersion;
  return {o.capture_index, o.t_s, analysis_params_to_json(params).dump(), result.dump()};
}

void check_against_stored(const CaptureOutcome& o, const AnalysisRecord& stored,
                          std::vector<std::string>& problems) {
  const nlohmann::json j = nlohmann::json::parse(stored.result_json, nullptr, false);
  const std::string what = o.capture_index == kFusedCaptureIndex
                               ? "the fused map"
                               : "capture " + std::to_string(o.capture_index);
  if (j.is_discarded() || !j.is_object()) {
    problems.push_back(what + ": its stored analysis is not JSON");
    return;
  }
  compare_with_stored(o.analysis, j, what, problems);
}

Expected<std::shared_ptr<const CaptureOutcome>> decode_capture(const CaptureRecord& r,
                                                               const AnalysisRecord* analysis,
                                                               const AnalysisParams& fallback,
                                                               std::vector<std::string>& problems) {
  const std::string what =
      "capture " + std::to_string(r.capture_index) + " at " + std::to_string(r.t_s) + " s";
  if (r.cloud_blob.empty()) return Error{what + ": no point cloud stored"};
  auto cloud = parse_ply_cloud(
      std::string_view(reinterpret_cast<const char*>(r.cloud_blob.data()), r.cloud_blob.size()),
      what + " cloud");
  if (!cloud) return cloud.error();
  auto out = std::make_shared<CaptureOutcome>();
  out->capture_index = r.capture_index;
  out->t_s = r.t_s;
  out->capture.cloud = std::move(*cloud);
  out->capture.left_bgr = image_of(r.left_png, what + " left image");
  out->capture.right_bgr = image_of(r.right_png, what + " right image");
  if (out->capture.left_bgr.empty() || out->capture.right_bgr.empty())
    problems.push_back(what + ": a stereo image is missing or not a PNG");
  out->capture.pose = r.pose;
  out->capture.reference_camera_right_m = r.reference_camera_right_m;
  fill_reference_image(out->capture.cloud, out->capture.left_bgr);

  AnalysisParams params = fallback;
  nlohmann::json stored;
  if (!analysis) {
    problems.push_back(what + ": no analysis stored; analysed with the mission's parameters");
  } else {
    const auto params_json = nlohmann::json::parse(analysis->params_json, nullptr, false);
    if (auto p = analysis_params_from_json(params_json, what + " analysis parameters"))
      params = *p;
    else
      problems.push_back(p.error().message);
    stored = nlohmann::json::parse(analysis->result_json, nullptr, false);
    if (!stored.is_object()) {
      problems.push_back(what + ": the stored analysis is not JSON");
      stored = nlohmann::json();
    }
  }
  out->analysis = analyze_cloud(out->capture.cloud, params);
  if (stored.is_object()) compare_with_stored(out->analysis, stored, what, problems);
  return std::shared_ptr<const CaptureOutcome>(std::move(out));
}

}  // namespace nadir
