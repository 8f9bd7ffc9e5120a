// nadir-cli stereo: a left/right image pair and its calibration -> point
// cloud, through the same StereoPipeline the mission uses.
#include <cctype>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>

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
};

// The matcher's cost volume is width x height x disparities 16-bit costs:
// 2^28 of them (512 MiB) is the most a command line may ask for.
constexpr double kMaxCostVolume = double(1u << 28);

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

int run_stereo(const StereoOptions& opt) {
  if (!opt.out_path.empty()) {
    if (Status s = check_output_path(opt.out_path); !s) return fail_bad_input(s.error().message);
    const std::string ext = lower_extension(opt.out_path);
    if (ext != ".ppm" && ext != ".ply")
      return fail_bad_input(opt.out_path + ": unknown cloud extension '" + ext +
                            "', expected .ppm (thesis format) or .ply");
  }
  Expected<StereoCalibration> calib = load_stereo_calibration(opt.calib_path);
  if (!calib) return fail_bad_input(calib.error().message);

  StereoParams params;
  params.algorithm = opt.algorithm == "bm" ? StereoAlgorithm::BM : StereoAlgorithm::SGBM;
  params.num_disparities = opt.num_disparities;
  params.min_disparity_px = opt.min_disparity_px;
  params.block_size = opt.block_size;
  if (Status s = validate_stereo_params(params); !s) return fail_bad_input(s.error().message);

  const cv::Size expected = calib->image_size;
  if (params.num_disparities + params.min_disparity_px >= expected.width)
    return fail_bad_input("--num-disparities " + std::to_string(params.num_disparities) +
                          " + --min-disparity " + std::to_string(params.min_disparity_px) +
                          " must stay below the image width of " + std::to_string(expected.width));
  if (double(expected.area()) * params.num_disparities > kMaxCostVolume)
    return fail_bad_input("--num-disparities " + std::to_string(params.num_disparities) + " at " +
                          std::to_string(expected.width) + "x" + std::to_string(expected.height) +
                          " needs more than 512 MiB of matching costs");
  auto left = read_image(opt.left_path, ImageColor::Bgr);
  if (!left) return fail_bad_input(left.error().message);
  // The right image is only matched, so grey is all the pipeline needs.
  auto right = read_image(opt.right_path, ImageColor::Gray);
  if (!right) return fail_bad_input(right.error().message);
  for (const auto& [path, image] :
       {std::pair{&opt.left_path, &left->image}, {&opt.right_path, &right->image}})
    if (image->size() != expected)
      return fail_bad_input(*path + ": image is " + std::to_string(image->cols) + "x" +
                            std::to_string(image->rows) + ", but " + opt.calib_path + " is for " +
                            std::to_string(expected.width) + "x" + std::to_string(expected.height));

  const StereoPipeline pipeline(*calib, params);
  if (!pipeline.status())
    return fail_bad_input(opt.calib_path + ": " + pipeline.status().error().message);
  StereoTimings t;
  Expected<PointCloud> cloud = pipeline.compute(left->image, right->image, &t);
  if (!cloud) return fail_internal(cloud.error().message);
  cloud->time = utc_timestamp();
  if (!opt.out_path.empty()) {
    if (Status s = save_cloud(opt.out_path, *cloud); !s) return fail_bad_input(s.error().message);
  }
  std::printf(
      "stereo: %zu points, density %.1f %%, %s %d disparities from %d; rectify %.1f ms, "
      "disparity %.1f ms, reproject %.1f ms, total %.1f ms\n",
      cloud->points.size(), 100.0 * cloud->density(), opt.algorithm.c_str(), params.num_disparities,
      params.min_disparity_px, t.rectify_ms, t.disparity_ms, t.reproject_ms, t.total_ms);
  return kExitOk;
}

const RegisterCommand kRegisterStereo{
    "stereo", "stereo pair + calibration -> point cloud (.ppm thesis format or .ply)",
    [](CLI::App& sub) -> std::function<int()> {
      auto opt = std::make_shared<StereoOptions>();
      sub.add_option("LEFT", opt->left_path, "left (reference) image")->required();
      sub.add_option("RIGHT", opt->right_path, "right image")->required();
      sub.add_option("--calib", opt->calib_path,
                     "stereo calibration, OpenCV YAML (K1 D1 K2 D2 R T)")
          ->required();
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
                     "matching window, odd pixels; 0 = 5 for sgbm, 15 for bm")
          ->check(integer_in(0, 255));
      return [opt] { return run_stereo(*opt); };
    }};

}  // namespace
}  // namespace nadir::cli
