// nadir-cli track: AprilTag detection on an image or a folder of frames, with
// the robot's range and offset by the area method and the pose method.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/cli/analysis_io.h"
#include "app/cli/buffered_report.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "engine/camera/camera_intrinsics.h"
#include "engine/common/file_bytes.h"
#include "engine/common/input_file.h"
#include "engine/common/printable_text.h"
#include "engine/common/stopwatch.h"
#include "engine/image/image_io.h"
#include "engine/tracking/tag_area_range.h"
#include "engine/tracking/tag_detector.h"
#include "engine/tracking/tag_pose.h"

namespace nadir::cli {
namespace {

using nlohmann::json;

struct TrackOptions {
  std::string input;
  std::string family = TagDetectorParams{}.family;
  int tag_id = -1;
  double tag_size_m = 0.305;
  double hfov_deg = 60.0;
  std::string intrinsics_path;
  std::optional<float> decimate;
  int threads = 2;
  std::string json_out;
};

Expected<std::vector<std::string>> list_inputs(const std::string& input) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(input, ec)) {
    // One file: a FIFO or device is refused here, before anything reads it.
    if (Status s = require_regular_file(input); !s) return s.error();
    return std::vector<std::string>{input};
  }
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(input, ec))
    if (entry.is_regular_file(ec) && has_image_extension(entry.path().string()))
      files.push_back(entry.path().string());
  if (ec) return Error{input + ": cannot list (" + ec.message() + ")"};
  if (files.empty()) return Error{input + ": no images (.png, .jpg, .jpeg)"};
  std::sort(files.begin(), files.end());
  return files;
}

json corners_json(const TagCorners& c) {
  json out = json::array();
  for (const cv::Point2d& p : c) out.push_back({p.x, p.y});
  return out;
}

Expected<std::optional<CameraIntrinsics>> load_intrinsics(const std::string& path) {
  if (path.empty()) return std::optional<CameraIntrinsics>{};
  if (Status s = require_regular_file(path); !s) return s.error();
  auto k = load_camera_intrinsics(path);
  if (!k) return k.error();
  return std::optional<CameraIntrinsics>{*k};
}

void print_table_header(FILE* table, const TrackOptions& opt, bool assumed_camera) {
  std::fprintf(
      table, "%s tags%s, %.3f m between the detection corners (--tag-size-m)\n", opt.family.c_str(),
      opt.tag_id >= 0 ? (" with id " + std::to_string(opt.tag_id)).c_str() : "", opt.tag_size_m);
  if (assumed_camera)
    std::fprintf(table,
                 "no --intrinsics: assuming a pinhole camera, principal point at the image "
                 "centre, horizontal field of view %.1f deg (--hfov-deg)\n",
                 opt.hfov_deg);
  std::fprintf(table,
               "per tag: centre (px), edge (px), decision margin; range by the pose method and "
               "by the area method; offset x (right) / y (down) of the camera axis by the pose "
               "method\n");
}

// The intrinsics an image is measured with: the file's (which must be for
// this image size) or a pinhole camera from the field of view.
Expected<CameraIntrinsics> intrinsics_for(const cv::Mat& image, const std::string& path,
                                          const std::optional<CameraIntrinsics>& from_file,
                                          const TrackOptions& opt) {
  if (!from_file) {
    auto assumed = CameraIntrinsics::from_hfov(image.cols, image.rows, opt.hfov_deg);
    if (!assumed) return Error{"--hfov-deg: " + assumed.error().message};
    return *assumed;
  }
  const CameraIntrinsics& k = *from_file;
  if (k.width != image.cols || k.height != image.rows)
    return Error{path + ": image is " + std::to_string(image.cols) + "x" +
                 std::to_string(image.rows) + " but " + opt.intrinsics_path + " is for " +
                 std::to_string(k.width) + "x" + std::to_string(k.height)};
  return k;
}

// One detection measured both ways: its JSON object and its table line.
std::pair<json, std::string> measure_detection(const TagDetection& d, const cv::Mat& image,
                                               const CameraIntrinsics& k, double tag_size_m) {
  json dj = {{"id", d.id},
             {"hamming", d.hamming},
             {"corners", corners_json(d.corners_px)},
             {"center_px", {d.center_px.x, d.center_px.y}},
             {"area_px", d.area_px},
             {"margin", d.decision_margin}};
  auto area = estimate_range_from_area(d.area_px, d.center_px, image.cols, image.rows, k.hfov_deg(),
                                       tag_size_m);
  dj["area_method"] =
      area ? json{{"range_m", area->range_m}, {"offset_m", {area->offset_x_m, area->offset_y_m}}}
           : json{{"error", area.error().message}};
  auto pose = estimate_tag_pose(d.corners_px, k, tag_size_m);
  dj["pose_method"] = pose ? json{{"range_m", pose->range_m},
                                  {"offset_m", {pose->offset_x_m, pose->offset_y_m}},
                                  {"tilt_deg", pose->tilt_deg},
                                  {"tilt_ambiguous", pose->tilt_ambiguous}}
                           : json{{"error", pose.error().message}};
  char line[240];
  if (pose && area)
    std::snprintf(line, sizeof line,
                  "  id %3d  centre (%6.1f, %6.1f)  edge %5.1f px  margin %5.1f  range %6.2f m "
                  "(area %6.2f m)  offset %+6.2f %+6.2f m\n",
                  d.id, d.center_px.x, d.center_px.y, std::sqrt(d.area_px), d.decision_margin,
                  pose->range_m, area->range_m, pose->offset_x_m, pose->offset_y_m);
  else
    std::snprintf(line, sizeof line,
                  "  id %3d  centre (%6.1f, %6.1f)  edge %5.1f px  margin %5.1f  no range: %s\n",
                  d.id, d.center_px.x, d.center_px.y, std::sqrt(d.area_px), d.decision_margin,
                  (pose ? area.error() : pose.error()).message.c_str());
  return {std::move(dj), line};
}

// One image: decoded, detected, every tag measured; its lines go to the table.
Expected<json> track_image(const std::string& path, TagDetector& detector,
                           const std::optional<CameraIntrinsics>& from_file,
                           const TrackOptions& opt, FILE* table, int& tags_found) {
  Stopwatch total;
  auto decoded = read_image(path, ImageColor::Gray);
  if (!decoded) return decoded.error();
  const cv::Mat& image = decoded->image;
  auto k = intrinsics_for(image, path, from_file, opt);
  if (!k) return k.error();
  Stopwatch detect_clock;
  auto found = detector.detect(image);
  const double detect_ms = detect_clock.elapsed_ms();
  if (!found) return Error{path + ": " + found.error().message};

  json detections = json::array();
  std::string lines;
  for (const TagDetection& d : *found) {
    auto [dj, line] = measure_detection(d, image, *k, opt.tag_size_m);
    lines += line;
    detections.push_back(std::move(dj));
  }
  tags_found += int(found->size());
  std::fprintf(table, "%s (%dx%d): %zu tag%s, detection %.1f ms\n%s", printable_text(path).c_str(),
               image.cols, image.rows, found->size(), found->size() == 1 ? "" : "s", detect_ms,
               lines.c_str());
  return json{{"path", path},
              {"width", image.cols},
              {"height", image.rows},
              {"detections", std::move(detections)},
              {"timings_ms", {{"detect", detect_ms}, {"total", total.elapsed_ms()}}}};
}

json camera_json(const std::optional<CameraIntrinsics>& from_file, const TrackOptions& opt) {
  if (!from_file)
    return {{"assumed", true},
            {"model",
             "pinhole, principal point at the image centre, focal length from the horizontal "
             "field of view"},
            {"hfov_deg", opt.hfov_deg}};
  const CameraIntrinsics& k = *from_file;
  return {{"assumed", false}, {"source", opt.intrinsics_path},
          {"fx", k.fx},       {"fy", k.fy},
          {"cx", k.cx},       {"cy", k.cy},
          {"width", k.width}, {"height", k.height}};
}

int run(const TrackOptions& opt) {
  if (Status s = check_output_paths({opt.json_out}); !s) return fail_bad_input(s.error().message);
  auto inputs = list_inputs(opt.input);
  if (!inputs) return fail_bad_input(inputs.error().message);

  TagDetectorParams params = TagDetectorParams::for_stills(opt.family);
  params.tag_id = opt.tag_id;
  params.threads = opt.threads;
  if (opt.decimate) params.quad_decimate = *opt.decimate;
  if (params.quad_decimate > 1.0f) params.refine_edges = true;
  auto detector = TagDetector::create(params);
  if (!detector) return fail_bad_input(detector.error().message);
  auto file_intrinsics = load_intrinsics(opt.intrinsics_path);
  if (!file_intrinsics) return fail_bad_input(file_intrinsics.error().message);

  // The table goes to stdout once every image is done, unless the JSON does.
  BufferedReport report;
  print_table_header(report.file(), opt, !*file_intrinsics);
  int tags_found = 0;
  json images = json::array();
  for (const std::string& path : *inputs) {
    auto image = track_image(path, *detector, *file_intrinsics, opt, report.file(), tags_found);
    if (!image) return fail_bad_input(image.error().message);
    images.push_back(std::move(*image));
  }
  if (inputs->size() > 1)
    std::fprintf(report.file(), "%d tags in %zu images\n", tags_found, inputs->size());
  if (opt.json_out.empty()) {
    report.print_to(stdout);
    return kExitOk;
  }
  const json out = {{"family", opt.family},
                    {"tag_id", opt.tag_id},
                    {"tag_size_m", opt.tag_size_m},
                    {"quad_decimate", params.quad_decimate},
                    {"camera", camera_json(*file_intrinsics, opt)},
                    {"images", std::move(images)}};
  if (Status s = write_json(opt.json_out, out, 2); !s) return fail_bad_input(s.error().message);
  if (opt.json_out != "-") report.print_to(stdout);
  return kExitOk;
}

const RegisterCommand kRegister{
    "track", "Detect AprilTags in an image or a folder; range and offset of the robot's tag",
    [](CLI::App& sub) -> std::function<int()> {
      auto opt = std::make_shared<TrackOptions>();
      sub.add_option("input", opt->input, "An image, or a folder of images (sorted by name)")
          ->required();
      sub.add_option("--family", opt->family, "AprilTag family")->capture_default_str();
      sub.add_option("--tag-id", opt->tag_id, "Only this tag id (-1: all)")
          ->capture_default_str()
          ->check(integer_in(-1, 65535));
      sub.add_option("--tag-size-m", opt->tag_size_m,
                     "Edge between the detection corners, metres (outer black edge for tag36h11)")
          ->capture_default_str()
          ->check(positive_up_to(100));
      auto* hfov = sub.add_option("--hfov-deg", opt->hfov_deg,
                                  "Horizontal field of view of the assumed pinhole camera")
                       ->capture_default_str()
                       ->check(finite_in(1, 179));
      sub.add_option("--intrinsics", opt->intrinsics_path,
                     "OpenCV YAML with K/camera_matrix and the image size")
          ->excludes(hfov);
      sub.add_option("--decimate", opt->decimate, "quad_decimate (default 1 for stills)")
          ->check(finite_in(1, 16));
      sub.add_option("--threads", opt->threads, "Detector threads")
          ->capture_default_str()
          ->check(integer_in(1, 64));
      sub.add_option("--json", opt->json_out,
                     "Write the results as JSON to OUT, or '-' for stdout");
      return [opt] { return run(*opt); };
    }};

}  // namespace
}  // namespace nadir::cli
