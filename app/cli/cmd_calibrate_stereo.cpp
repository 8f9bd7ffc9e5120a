// nadir-cli calibrate-stereo: chessboard pairs -> the stereo calibration YAML
// that `stereo --calib` and the console's --stereo-calib read, with the
// figures that say whether the calibration is any good.
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <optional>

#include "app/cli/analysis_io.h"
#include "app/cli/buffered_report.h"
#include "app/cli/calibration_inputs.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "engine/common/printable_text.h"
#include "engine/image/image_io.h"
#include "engine/stereo/stereo_calibrator.h"

namespace nadir::cli {
namespace {

struct CalibrateOptions {
  std::string left_pattern, right_pattern, list_path, out_path, json_out;
  std::string board = "9x6";
  double square_m = 0;
  double outlier_factor = StereoCalibratorOptions{}.outlier_factor;
  double min_outlier_px = StereoCalibratorOptions{}.min_outlier_px;
};

Expected<cv::Size> parse_board(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w < 2 || h < 2 || w > 100 || h > 100)
    return Error{"--board '" + text +
                 "': expected inner corners as COLSxROWS, e.g. 9x6 (each 2..100)"};
  return cv::Size(w, h);
}

// A file name as the report prints it (escaped: it may hold any bytes).
std::string file_name(const std::string& path) {
  return printable_text(std::filesystem::path(path).filename().string());
}

struct Detections {
  std::vector<CalibrationView> views;
  std::vector<std::string> not_found;  // one line per pair not used, and why
  cv::Size image_size;
};

// One image's outcome; `status` is the progress line's word for it.
struct ImageResult {
  std::optional<ChessboardCorners> corners;
  cv::Size size;
  std::string why, status;
};

ImageResult detect(const std::string& path, cv::Size board) {
  ImageResult r;
  auto image = read_image(path, ImageColor::Gray);
  if (!image) {
    r.why = printable_text(image.error().message);
    r.status = "unreadable";
    return r;
  }
  r.size = image->image.size();
  r.corners = find_chessboard_corners(image->image, board);
  if (!r.corners) {
    r.why = printable_text(path) + ": board not found";
    r.status = "board NOT found";
    return r;
  }
  const ChessboardCorners& c = *r.corners;
  r.status = std::to_string(c.corners.size()) + " corners, " +
             (c.sector_detector
                  ? std::string("sector detector")
                  : "sub-pixel window " + std::to_string(2 * c.refine_half_window_px + 1) + " px");
  return r;
}

std::string size_text(cv::Size s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height);
}

// The image size of the calibration: the most common among the pairs whose
// board was found in both images.
cv::Size common_size(const std::vector<std::pair<ImageResult, ImageResult>>& results) {
  std::map<std::pair<int, int>, int> votes;
  for (const auto& [l, r] : results)
    if (l.corners && r.corners && l.size == r.size) ++votes[{l.size.width, l.size.height}];
  std::pair<int, int> best{0, 0};
  int most = 0;
  for (const auto& [s, n] : votes)
    if (n > most) {
      most = n;
      best = s;
    }
  return cv::Size(best.first, best.second);
}

// A line per pair into the report, and on a terminal also to stderr as it
// happens (the report itself is printed only once the calibration is written).
Detections detect_all(const std::vector<ImagePair>& pairs, cv::Size board, std::FILE* report) {
  const bool live = isatty(STDERR_FILENO);
  std::vector<std::pair<ImageResult, ImageResult>> results;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    results.emplace_back(detect(pairs[i].left_path, board), detect(pairs[i].right_path, board));
    const auto& [l, r] = results.back();
    char line[1024];
    std::snprintf(line, sizeof line, "calibrate-stereo: [%2zu/%zu] %s: %s | %s: %s%s\n", i + 1,
                  pairs.size(), file_name(pairs[i].left_path).c_str(), l.status.c_str(),
                  file_name(pairs[i].right_path).c_str(), r.status.c_str(),
                  l.corners && r.corners ? "" : "  -> pair not used");
    std::fputs(line, report);
    if (live) std::fputs(line, stderr);
  }
  Detections d;
  d.image_size = common_size(results);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto& [l, r] = results[i];
    if (!l.corners || !r.corners) {
      d.not_found.push_back(l.why.empty() ? r.why : r.why.empty() ? l.why : l.why + "; " + r.why);
      continue;
    }
    if (l.size != d.image_size || r.size != d.image_size) {
      d.not_found.push_back(printable_text(pairs[i].left_path) + " + " +
                            file_name(pairs[i].right_path) + ": " + size_text(l.size) + " / " +
                            size_text(r.size) + ", the other pairs are " + size_text(d.image_size));
      continue;
    }
    CalibrationView v{file_name(pairs[i].left_path) + " + " + file_name(pairs[i].right_path),
                      l.corners->corners, r.corners->corners};
    if (align_corner_order(v.left, v.right))
      std::fprintf(report, "calibrate-stereo: %s: right corners listed in reverse, reordered\n",
                   v.name.c_str());
    d.views.push_back(std::move(v));
  }
  return d;
}

void print_camera(std::FILE* out, const char* name, const cv::Mat& K, const cv::Mat& D) {
  std::fprintf(out, "  %s camera: fx %.2f fy %.2f px, cx %.2f cy %.2f px, distortion", name,
               K.at<double>(0, 0), K.at<double>(1, 1), K.at<double>(0, 2), K.at<double>(1, 2));
  for (int i = 0; i < int(D.total()); ++i) std::fprintf(out, " %.4f", D.at<double>(i));
  std::fprintf(out, "\n");
}

void print_report(std::FILE* out, const StereoCalibrationReport& r, const Detections& d) {
  std::fprintf(out, "calibrate-stereo: per-view reprojection error (px, left / right):\n");
  for (const ViewError& v : r.views)
    std::fprintf(out, "  %-28s %6.3f / %6.3f%s\n", v.name.c_str(), v.left_rms_px, v.right_rms_px,
                 v.dropped ? "  DROPPED (outlier)" : "");
  for (const std::string& n : r.notes) std::fprintf(out, "  note: %s\n", n.c_str());
  for (const std::string& n : d.not_found) std::fprintf(out, "  not used: %s\n", n.c_str());
  const StereoCalibration& c = r.calibration;
  std::fprintf(out,
               "  views used: %d of %zu pairs; RMS reprojection error %.3f px (stereo), each "
               "camera alone %.3f / %.3f px\n",
               r.views_used, r.views.size() + d.not_found.size(), r.rms_px, r.left_rms_px,
               r.right_rms_px);
  print_camera(out, "left ", c.K1, c.D1);
  print_camera(out, "right", c.K2, c.D2);
  cv::Mat rvec;
  cv::Rodrigues(c.R, rvec);
  std::fprintf(out,
               "  baseline %.4f m (T = %.4f %.4f %.4f m), rotation between the cameras %.3f deg\n",
               c.baseline_m(), c.T.at<double>(0), c.T.at<double>(1), c.T.at<double>(2),
               cv::norm(rvec) * 180.0 / CV_PI);
  std::fprintf(out,
               "  rectified: focal length %.2f px; epipolar error on the corners %.3f px RMS, "
               "%.3f px max\n",
               r.rectified_f_px, r.epipolar_rms_px, r.epipolar_max_px);
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

Expected<PairedImages> gather(const CalibrateOptions& o) {
  if (!o.list_path.empty()) {
    if (!o.left_pattern.empty() || !o.right_pattern.empty())
      return Error{"give either --list or --left/--right, not both"};
    return read_image_list(o.list_path);
  }
  if (o.left_pattern.empty() || o.right_pattern.empty())
    return Error{
        "give the images: --left 'DIR/left*.jpg' --right 'DIR/right*.jpg', or --list FILE"};
  return pair_glob_patterns(o.left_pattern, o.right_pattern);
}

int run_calibrate(const CalibrateOptions& o) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  if (Status s = check_output_paths({o.out_path, o.json_out}); !s)
    return fail_bad_input(s.error().message);
  auto board = parse_board(o.board);
  if (!board) return fail_bad_input(board.error().message);
  auto pairs = gather(o);
  if (!pairs) return fail_bad_input(pairs.error().message);
  // The report goes to stdout once the calibration is written, unless the
  // JSON does: an error is then the only line on stderr.
  BufferedReport report;
  std::FILE* out = report.file();
  for (const std::string& u : pairs->unpaired)
    std::fprintf(out, "calibrate-stereo: %s has no partner image: not used\n",
                 printable_text(u).c_str());

  const Detections d = detect_all(pairs->pairs, *board, out);
  const ChessboardSpec spec{*board, o.square_m};
  StereoCalibratorOptions copt;
  copt.outlier_factor = o.outlier_factor;
  copt.min_outlier_px = o.min_outlier_px;
  auto calibrated = calibrate_stereo_rig(d.views, spec, d.image_size, copt);
  if (!calibrated)
    return fail_bad_input(calibrated.error().message + " (the board was found in both images of " +
                          std::to_string(d.views.size()) + " of " +
                          std::to_string(pairs->pairs.size()) + " pairs)");
  print_report(out, *calibrated, d);

  StereoCalibration calib = calibrated->calibration;
  char comment[256];
  std::snprintf(comment, sizeof comment,
                "nadir-cli calibrate-stereo %s: %d views of a %dx%d board, %.4f m squares; RMS "
                "%.3f px, rectified epipolar error %.3f px RMS",
                utc_now().c_str(), calibrated->views_used, board->width, board->height, o.square_m,
                calibrated->rms_px, calibrated->epipolar_rms_px);
  calib.comment = comment;
  if (!o.out_path.empty()) {
    if (Status s = save_stereo_calibration(o.out_path, calib); !s)
      return fail_bad_input(s.error().message);
    std::fprintf(out, "calibrate-stereo: wrote %s\n", printable_text(o.out_path).c_str());
  }
  if (!o.json_out.empty()) {
    const nlohmann::json j = {{"rms_px", calibrated->rms_px},
                              {"baseline_m", calib.baseline_m()},
                              {"fx_px", calib.K1.at<double>(0, 0)},
                              {"images_used", calibrated->views_used},
                              {"epipolar_rms_px", calibrated->epipolar_rms_px}};
    if (Status s = write_json(o.json_out, j); !s) return fail_bad_input(s.error().message);
  }
  if (o.json_out != "-") report.print_to(stdout);
  return kExitOk;
}

const RegisterCommand kRegisterCalibrateStereo{
    "calibrate-stereo",
    "chessboard image pairs -> stereo calibration YAML (for stereo --calib and --stereo-calib)",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<CalibrateOptions>();
      sub.add_option("--left", o->left_pattern, "left images, a glob pattern: 'DIR/left*.jpg'");
      sub.add_option("--right", o->right_pattern,
                     "right images, a glob pattern; paired with the left by the wildcard part");
      sub.add_option("--list", o->list_path,
                     "an OpenCV image list (XML/YAML) alternating left and right, as "
                     "stereo_calib.xml");
      sub.add_option("--board", o->board, "inner corners COLSxROWS (default 9x6)");
      sub.add_option("--square-m", o->square_m, "side of one chessboard square, metres")
          ->required()
          ->check(positive_up_to(10));
      sub.add_option("--out", o->out_path, "write the calibration (OpenCV YAML)");
      sub.add_option("--json", o->json_out, "write the figures as JSON to a file, or - for stdout");
      sub.add_option("--outlier-factor", o->outlier_factor,
                     "drop a view whose error exceeds this x the median view's (default 2)")
          ->check(finite_in(1, 1000));
      sub.add_option("--outlier-min-px", o->min_outlier_px,
                     "... and this many pixels (default 0.3)")
          ->check(finite_in(0, 1000));
      return [o] { return run_calibrate(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
