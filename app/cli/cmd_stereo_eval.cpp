// nadir-cli stereo-eval: Nadir's matcher against ground-truth disparity (the
// Middlebury metrics), side by side with OpenCV's StereoSGBM at its sample
// defaults on the same rectified pair, in the same run.
#include <time.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>

#include "app/cli/analysis_io.h"
#include "app/cli/buffered_report.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "engine/common/printable_text.h"
#include "engine/image/image_io.h"
#include "engine/stereo/disparity_eval.h"
#include "engine/stereo/stereo_settings.h"

namespace nadir::cli {
namespace {

struct EvalOptions {
  std::string left_path, right_path, gt_path, json_out, settings = "chosen";
  double gt_scale = 1.0;
  int num_disparities = 0;  // 0: from the ground truth
};

double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

// As OpenCV's stereo_match sample reads them (IMREAD_UNCHANGED), so its
// SGBM sees the channels it would: colour stays BGR, a grey file grey.
Expected<cv::Mat> read_pair_image(const std::string& path) {
  auto decoded = read_image(path, ImageColor::Bgr);
  if (!decoded) return decoded.error();
  cv::Mat image = std::move(decoded->image);
  std::vector<cv::Mat> bgr;
  cv::split(image, bgr);
  if (cv::norm(bgr[0], bgr[1], cv::NORM_INF) == 0 && cv::norm(bgr[0], bgr[2], cv::NORM_INF) == 0)
    return bgr[0];
  return image;
}

nlohmann::json scores_json(const DisparityScores& s) {
  return {{"bad1", s.bad1}, {"bad2", s.bad2}, {"mae_px", s.mae_px}, {"density", s.density}};
}

void print_row(std::FILE* out, const char* name, const DisparityScores& s, double ms) {
  std::fprintf(out, "  %-34s %7.2f %7.2f %7.3f %9.1f %8.1f\n", name, 100 * s.bad1, 100 * s.bad2,
               s.mae_px, 100 * s.density, ms);
}

int run_eval(const EvalOptions& o) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  if (Status s = check_output_paths({o.json_out}); !s) return fail_bad_input(s.error().message);
  auto settings = parse_stereo_settings(o.settings);
  if (!settings) return fail_bad_input("--settings: " + settings.error().message);
  auto left = read_pair_image(o.left_path);
  if (!left) return fail_bad_input(left.error().message);
  auto right = read_pair_image(o.right_path);
  if (!right) return fail_bad_input(right.error().message);
  if (left->size() != right->size() || left->channels() != right->channels())
    return fail_bad_input(o.right_path + ": differs from " + o.left_path + " in size or channels");
  auto gt_file = read_image(o.gt_path, ImageColor::GrayKeepDepth);
  if (!gt_file) return fail_bad_input(gt_file.error().message);
  const cv::Mat* gt = &gt_file->image;
  if (Status s = check_ground_truth(*gt, left->size(), o.gt_path); !s)
    return fail_bad_input(s.error().message);
  const int num =
      o.num_disparities > 0 ? o.num_disparities : disparities_for_ground_truth(*gt, o.gt_scale);
  if (num % 16 != 0 || num > 1024)
    return fail_bad_input("--num-disparities " + std::to_string(num) +
                          ": must be a positive multiple of 16, at most 1024");
  if (num >= left->cols)
    return fail_bad_input("--num-disparities " + std::to_string(num) +
                          " must stay below the image width of " + std::to_string(left->cols));
  // OpenCV's sample SGBM (MODE_SGBM) keeps a 16-bit cost per pixel and
  // disparity: Aloe needs 0.32 G of them; refuse what would need over 1 GiB.
  if (double(left->total()) * num > double(1u << 29))
    return fail_bad_input("--num-disparities " + std::to_string(num) + " at " +
                          std::to_string(left->cols) + "x" + std::to_string(left->rows) +
                          " needs more than 1 GiB of matching costs");

  StereoParams params = settings->params;
  params.min_disparity_px = 0;
  params.num_disparities = num;
  params.max_depth_m = 1e9;  // no depth filter: only disparities are scored
  double t0 = cpu_ms();
  auto nadir_disp = nadir_rectified_disparity(*left, *right, params);
  const double nadir_ms = cpu_ms() - t0;
  if (!nadir_disp) return fail_bad_input(nadir_disp.error().message);
  t0 = cpu_ms();
  const cv::Mat opencv_disp = opencv_sample_sgbm_disparity(*left, *right, num);
  const double opencv_ms = cpu_ms() - t0;
  auto nadir = score_disparity(*nadir_disp, *gt, o.gt_scale);
  auto opencv = score_disparity(opencv_disp, *gt, o.gt_scale);
  if (!nadir || !opencv) return fail_bad_input((nadir ? opencv : nadir).error().message);

  // The table goes to stdout after the JSON is written, unless the JSON does.
  BufferedReport report;
  std::FILE* out = report.file();
  std::fprintf(out,
               "stereo-eval: %s / %s, %dx%d; ground truth %s (disparity = value / %g), %ld "
               "pixels with ground truth; both matchers search %d disparities from 0\n",
               printable_text(o.left_path).c_str(), printable_text(o.right_path).c_str(),
               left->cols, left->rows, printable_text(o.gt_path).c_str(), o.gt_scale,
               nadir->gt_pixels, num);
  std::fprintf(out, "  %-34s %7s %7s %7s %9s %8s\n", "matcher", "bad1 %", "bad2 %", "mae px",
               "density %", "cpu ms");
  print_row(out, ("nadir (" + printable_text(o.settings) + ")").c_str(), *nadir, nadir_ms);
  print_row(out, "OpenCV StereoSGBM, sample defaults", *opencv, opencv_ms);
  std::fprintf(out,
               "  bad1/bad2: matched pixels off by more than 1/2 px, as a share of all pixels "
               "with ground truth; density: their share with a match; nadir: %s\n",
               settings->spec.c_str());
  if (!o.json_out.empty()) {
    const nlohmann::json j = {{"nadir", scores_json(*nadir)},
                              {"opencv_sgbm", scores_json(*opencv)}};
    if (Status s = write_json(o.json_out, j); !s) return fail_bad_input(s.error().message);
  }
  if (o.json_out != "-") report.print_to(stdout);
  return kExitOk;
}

const RegisterCommand kRegisterStereoEval{
    "stereo-eval",
    "rectified pair + ground-truth disparity -> Middlebury scores, Nadir beside OpenCV SGBM",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<EvalOptions>();
      sub.add_option("LEFT", o->left_path, "left (reference) image, rectified")->required();
      sub.add_option("RIGHT", o->right_path, "right image, rectified")->required();
      sub.add_option("--gt", o->gt_path,
                     "ground-truth disparity of the left image (8- or 16-bit PNG, 0 = unknown)")
          ->required();
      sub.add_option("--gt-scale", o->gt_scale,
                     "disparity = PNG value / K (1 for Middlebury 2005/2006 full size, e.g. 4 "
                     "for 2003 quarter size; default 1)")
          ->check(positive_up_to(1024));
      sub.add_option("--num-disparities", o->num_disparities,
                     "search width for both matchers (default: covers the ground truth)")
          ->check(integer_in(0, 1024));
      sub.add_option("--settings", o->settings,
                     "Nadir's matcher: chosen (default), before, or a spec like "
                     "'mode=3way;band=1;p2=32'");
      sub.add_option("--json", o->json_out, "write the scores as JSON to a file, or - for stdout");
      return [o] { return run_eval(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
