// nadir-cli stereo: a left/right image pair and its calibration (or the
// focal length and baseline of an already rectified pair) -> point cloud,
// through the same StereoPipeline the mission uses.
#include <cctype>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "engine/cloud/cloud_file.h"
#include "engine/common/input_file.h"
#include "engine/common/printable_text.h"
#include "engine/image/image_io.h"
#include "engine/stereo/stereo_pipeline.h"

namespace nadir::cli {
namespace {

struct StereoOptions {
  std::string left_path, right_path, calib_path, out_path;
  std::string algorithm = "sgbm";
  int num_disparities = StereoParams{}.num_disparities;
  int min_disparity_px = StereoParams{}.min_disparity_px;
  int block_size = StereoParams{}.block_size;
  std::optional<double> near_m, far_m;
  // --rectified: the images need no rectification; the rig is K = [f 0 cx;
  // 0 f cy] for both cameras, the right one baseline_m to the right.
  bool rectified = false;
  std::optional<double> focal_px, baseline_m, cx_px, cy_px;
};

// The matcher's cost volume is width x height x disparities 16-bit costs:
// 2^29 of them (1 GiB) is the most a command line may ask for (a real
// rectified pair such as Middlebury's Aloe, 1282x1110 with 208 disparities,
// needs 0.3 G; the 3-way matcher keeps only a few rows of them at a time).
constexpr double kMaxCostVolume = double(1u << 29);

// The capture time as one token, as the thesis format wants it.
std::string utc_timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// --calib FILE or --rectified with its rig, never both.
Status check_rig_flags(const StereoOptions& o) {
  if (o.rectified == !o.calib_path.empty())
    return Error{"give either --calib FILE or --rectified --focal-px F --baseline-m B"};
  if (!o.rectified && (o.focal_px || o.baseline_m || o.cx_px || o.cy_px))
    return Error{"--focal-px, --baseline-m, --cx and --cy go with --rectified, not --calib"};
  if (o.rectified && (!o.focal_px || !o.baseline_m))
    return Error{"--rectified needs --focal-px F and --baseline-m B"};
  return Ok{};
}

// The ideal rig of an already rectified pair of this size.
Expected<StereoCalibration> rectified_rig(const StereoOptions& o, cv::Size image_size) {
  const double cx = o.cx_px.value_or(0.5 * (image_size.width - 1));
  const double cy = o.cy_px.value_or(0.5 * (image_size.height - 1));
  if (!(cx >= 0 && cx < image_size.width && cy >= 0 && cy < image_size.height))
    return Error{"--cx/--cy: the principal point must lie inside the image"};
  return make_rectified_stereo_rig(image_size, *o.focal_px, *o.baseline_m, cx, cy);
}

// The matcher: the command's options, the disparity range from --near-m and
// --far-m when given; the range must fit the rig's image and memory.
Expected<StereoParams> params_of(const StereoOptions& o, const StereoCalibration& calib) {
  StereoParams params;
  params.algorithm = o.algorithm == "bm" ? StereoAlgorithm::BM : StereoAlgorithm::SGBM;
  params.num_disparities = o.num_disparities;
  params.min_disparity_px = o.min_disparity_px;
  params.block_size = o.block_size;
  if (o.near_m || o.far_m) {
    if (!o.near_m || !o.far_m) return Error{"--near-m and --far-m go together"};
    if (!(*o.far_m > *o.near_m)) return Error{"--near-m/--far-m: need near < far (metres)"};
    params = stereo_params_for_depth_range(calib, *o.near_m, *o.far_m, params);
  }
  if (Status s = validate_stereo_params(params); !s) return s.error();
  const cv::Size size = calib.image_size;
  const std::string range = o.near_m ? "--near-m/--far-m give " : "";
  if (params.num_disparities + params.min_disparity_px >= size.width)
    return Error{range + "--num-disparities " + std::to_string(params.num_disparities) +
                 " + --min-disparity " + std::to_string(params.min_disparity_px) +
                 " must stay below the image width of " + std::to_string(size.width)};
  if (double(size.area()) * params.num_disparities > kMaxCostVolume)
    return Error{range + "--num-disparities " + std::to_string(params.num_disparities) + " at " +
                 std::to_string(size.width) + "x" + std::to_string(size.height) +
                 " needs more than 1 GiB of matching costs"};
  return params;
}

int run_stereo(const StereoOptions& opt) {
  if (!opt.out_path.empty()) {
    if (Status s = check_output_path(opt.out_path); !s) return fail_bad_input(s.error().message);
    const std::string ext = lower_extension(opt.out_path);
    if (ext != ".ppm" && ext != ".ply")
      return fail_bad_input(opt.out_path + ": unknown cloud extension '" + ext +
                            "', expected .ppm (thesis format) or .ply");
  }
  if (Status s = check_rig_flags(opt); !s) return fail_bad_input(s.error().message);
  // A calibration file is checked before any image is read; a rectified
  // rig takes its size from the left image.
  std::optional<StereoCalibration> calib;
  std::optional<StereoParams> params;
  if (!opt.rectified) {
    Expected<StereoCalibration> loaded = load_stereo_calibration(opt.calib_path);
    if (!loaded) return fail_bad_input(loaded.error().message);
    auto p = params_of(opt, *loaded);
    if (!p) return fail_bad_input(p.error().message);
    calib = *loaded;
    params = *p;
  }
  auto left = read_image(opt.left_path, ImageColor::Bgr);
  if (!left) return fail_bad_input(left.error().message);
  // The right image is only matched, so grey is all the pipeline needs.
  auto right = read_image(opt.right_path, ImageColor::Gray);
  if (!right) return fail_bad_input(right.error().message);
  if (opt.rectified) {
    Expected<StereoCalibration> rig = rectified_rig(opt, left->image.size());
    if (!rig) return fail_bad_input(rig.error().message);
    auto p = params_of(opt, *rig);
    if (!p) return fail_bad_input(p.error().message);
    calib = *rig;
    params = *p;
  }
  const std::string rig_name = opt.rectified ? std::string("--rectified") : opt.calib_path;
  const cv::Size expected = calib->image_size;
  for (const auto& [path, image] :
       {std::pair{&opt.left_path, &left->image}, {&opt.right_path, &right->image}})
    if (image->size() != expected)
      return fail_bad_input(*path + ": image is " + std::to_string(image->cols) + "x" +
                            std::to_string(image->rows) + ", but " + rig_name + " is for " +
                            std::to_string(expected.width) + "x" + std::to_string(expected.height));

  const StereoPipeline pipeline(*calib, *params);
  if (!pipeline.status())
    return fail_bad_input(rig_name + ": " + pipeline.status().error().message);
  StereoTimings t;
  Expected<PointCloud> cloud = pipeline.compute(left->image, right->image, &t);
  if (!cloud) return fail_internal(cloud.error().message);
  cloud->time = utc_timestamp();
  if (!opt.out_path.empty()) {
    if (Status s = save_cloud(opt.out_path, *cloud); !s) return fail_bad_input(s.error().message);
  }
  std::printf(
      "stereo: %zu points, density %.1f %%, %s %d disparities from %d, depths kept %.2f-%.2f m "
      "(--near-m/--far-m); rectify %.1f ms, disparity %.1f ms, reproject %.1f ms, total %.1f ms\n",
      cloud->points.size(), 100.0 * cloud->density(), opt.algorithm.c_str(),
      params->num_disparities, params->min_disparity_px, params->min_depth_m, params->max_depth_m,
      t.rectify_ms, t.disparity_ms, t.reproject_ms, t.total_ms);
  return kExitOk;
}

const RegisterCommand kRegisterStereo{
    "stereo", "stereo pair + calibration -> point cloud (.ppm thesis format or .ply)",
    [](CLI::App& sub) -> std::function<int()> {
      auto opt = std::make_shared<StereoOptions>();
      sub.add_option("LEFT", opt->left_path, "left (reference) image")->required();
      sub.add_option("RIGHT", opt->right_path, "right image")->required();
      sub.add_option("--calib", opt->calib_path,
                     "stereo calibration, OpenCV YAML (K1 D1 K2 D2 R T), e.g. from "
                     "calibrate-stereo");
      sub.add_flag("--rectified", opt->rectified,
                   "the pair is already rectified: give --focal-px and --baseline-m instead of "
                   "--calib");
      sub.add_option("--focal-px", opt->focal_px, "--rectified: focal length, pixels")
          ->check(positive_up_to(1e6));
      sub.add_option("--baseline-m", opt->baseline_m, "--rectified: baseline, metres")
          ->check(positive_up_to(100));
      sub.add_option("--cx", opt->cx_px, "--rectified: principal point column (default centre)")
          ->check(finite_in(0, 1e6));
      sub.add_option("--cy", opt->cy_px, "--rectified: principal point row (default centre)")
          ->check(finite_in(0, 1e6));
      sub.add_option("--near-m", opt->near_m,
                     "nearest depth to match, metres (with --far-m: sets the disparity range)")
          ->check(positive_up_to(1e4));
      sub.add_option("--far-m", opt->far_m, "farthest depth to match, metres")
          ->check(positive_up_to(1e4));
      sub.add_option("--out", opt->out_path, "write the cloud: .ppm (thesis format) or .ply");
      sub.add_option("--algorithm", opt->algorithm, "matcher: sgbm (default) or bm")
          ->transform(CLI::IsMember({"sgbm", "bm"}, CLI::ignore_case));
      sub.add_option("--num-disparities", opt->num_disparities,
                     "disparity search width in pixels, a multiple of 16 (default 64)")
          ->check(integer_in(16, 1024));
      sub.add_option("--min-disparity", opt->min_disparity_px,
                     "smallest disparity searched, pixels (default 0)")
          ->check(integer_in(0, 1024));
      sub.add_option("--block-size", opt->block_size,
                     "matching window, odd pixels; 0 = 3 for sgbm, 15 for bm")
          ->check(integer_in(0, 255));
      return [opt] { return run_stereo(*opt); };
    }};

}  // namespace
}  // namespace nadir::cli
