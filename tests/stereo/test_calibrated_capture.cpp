// End to end on real images: calibrate-stereo writes a calibration of the
// opencv-doc rig, the real-rig capture path (--stereo-calib with folders of
// frames) reads it, and the chessboard in each captured cloud is a plane.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/stereo/chessboard.h"
#include "mission/camera/camera_stereo_source.h"
#include "tests/stereo/opencv_doc_data.h"
#include "tests/support/cli_test.h"

namespace nadir {
namespace {

namespace fs = std::filesystem;

struct Planarity {
  double rms_m = 0;         // all board points about their least-squares plane
  double inlier_rms_m = 0;  // the points within kInlierM of the plane, refitted
  double inlier_share = 0;  // their share of the board points
  double distance_m = 0;    // mean depth of the board points
  double coverage = 0;      // share of the board's pixels with a point
};

// Points farther than this from the board plane are matching blunders (the
// squares repeat along the rows, so a wrong match is one square pair off:
// centimetres), not depth noise (millimetres).
constexpr double kInlierM = 0.01;

// The board's pixels in the rectified left image: the quadrilateral of its
// outermost inner corners (all chessboard squares, no margin).
cv::Mat board_mask(const std::vector<cv::Point2f>& corners, cv::Size inner, cv::Size image) {
  const int w = inner.width, n = int(corners.size());
  std::vector<cv::Point> quad;
  for (int i : {0, w - 1, n - 1, n - w}) quad.emplace_back(cv::Point(corners[std::size_t(i)]));
  cv::Mat mask = cv::Mat::zeros(image, CV_8U);
  cv::fillConvexPoly(mask, quad, 255);
  return mask;
}

// Least-squares plane: centroid, unit normal, RMS distance.
double fit_plane(const std::vector<Eigen::Vector3d>& pts, Eigen::Vector3d& centroid,
                 Eigen::Vector3d& normal) {
  centroid = Eigen::Vector3d::Zero();
  for (const auto& p : pts) centroid += p;
  centroid /= double(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  normal = eig.eigenvectors().col(0);
  return std::sqrt(std::max(0.0, eig.eigenvalues()(0)) / double(pts.size()));
}

Planarity board_planarity(const PointCloud& cloud, const cv::Mat& mask) {
  std::vector<Eigen::Vector3d> pts;
  for (const CloudPoint& p : cloud.points)
    if (mask.at<std::uint8_t>(p.row, p.col)) pts.emplace_back(p.x_m, p.y_m, p.z_m);
  Planarity r;
  r.coverage = double(pts.size()) / std::max(1, cv::countNonZero(mask));
  if (pts.size() < 100) return r;
  Eigen::Vector3d c, n;
  r.rms_m = fit_plane(pts, c, n);
  r.distance_m = c.z();
  std::vector<Eigen::Vector3d> in = pts;
  for (int round = 0; round < 5; ++round) {  // refit on the points near the last plane
    std::vector<Eigen::Vector3d> next;
    for (const auto& p : pts)
      if (std::abs((p - c).dot(n)) < kInlierM) next.push_back(p);
    if (next.size() < 100) break;
    in = std::move(next);
    r.inlier_rms_m = fit_plane(in, c, n);
  }
  r.inlier_share = double(in.size()) / double(pts.size());
  return r;
}

// Nearest and farthest corner of the board from the left camera, as the
// calibration sees it (the board's pose from its corners).
std::pair<double, double> board_depth_range_m(const StereoCalibration& calib,
                                              const std::vector<cv::Point2f>& corners) {
  const std::vector<cv::Point3f> object = chessboard_object_points({{9, 6}, 0.025});
  cv::Mat rvec, tvec, R;
  cv::solvePnP(object, corners, calib.K1, calib.D1, rvec, tvec);
  cv::Rodrigues(rvec, R);
  double near = 1e9, far = 0;
  for (const cv::Point3f& o : object) {
    const cv::Mat p = R * (cv::Mat_<double>(3, 1) << o.x, o.y, o.z) + tvec;
    near = std::min(near, p.at<double>(2));
    far = std::max(far, p.at<double>(2));
  }
  return {near, far};
}

class CalibratedCapture : public testing::CliTest {};

TEST_F(CalibratedCapture, ChessboardIsPlanarThroughTheRealRigPath) {
  if (const std::string m = testing::missing_opencv_doc_files(testing::opencv_calibration_files());
      !m.empty())
    GTEST_SKIP() << m;
  const std::string data = testing::opencv_doc_data_dir();
  // The calibration, written by the command a user runs.
  const fs::path rig = dir_ / "rig.yaml";
  const fs::path figures = dir_ / "figures.json";
  const testing::CliRun cal =
      run("calibrate-stereo --list " + data + "/stereo_calib.xml --square-m 0.025 --out " +
          rig.string() + " --json " + figures.string());
  ASSERT_EQ(cal.status, 0) << cal.err;
  EXPECT_EQ(cal.err, "") << "stderr is for errors";
  const nlohmann::json j = nlohmann::json::parse(testing::slurp(figures));
  EXPECT_EQ(j.size(), 5u) << j.dump();
  for (const char* key : {"rms_px", "baseline_m", "fx_px", "images_used", "epipolar_rms_px"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["images_used"], 13);
  EXPECT_NE(cal.out.find("[13/13]"), std::string::npos) << "a line per pair: " << cal.out;
  EXPECT_NE(cal.out.find("epipolar error on the corners"), std::string::npos) << cal.out;

  auto calib = load_stereo_calibration(rig.string());
  ASSERT_TRUE(calib.ok()) << calib.error().message;
  double sum_sq = 0, smooth_worst_m = 0;
  int under_2mm = 0;
  for (const std::string& id : testing::opencv_calibration_ids()) {
    // One pair as the two cameras' frame folders.
    const fs::path pair_dir = dir_ / id;
    fs::create_directories(pair_dir / "left");
    fs::create_directories(pair_dir / "right");
    fs::copy_file(data + "/left" + id + ".jpg", pair_dir / "left" / "0.jpg");
    fs::copy_file(data + "/right" + id + ".jpg", pair_dir / "right" / "0.jpg");
    // Matched at the board's measured distance (+-20 %), as a user checking
    // the calibration would set the range.
    auto left_corners = find_chessboard_corners(
        testing::read_opencv_doc_image("left" + id + ".jpg", ImageColor::Gray), {9, 6});
    ASSERT_TRUE(left_corners);
    const auto [near_m, far_m] = board_depth_range_m(*calib, left_corners->corners);
    CameraStereoOptions options;
    options.min_depth_m = 0.8 * near_m;
    options.max_depth_m = 1.2 * far_m;
    auto source = open_stereo_cameras(rig.string(), (pair_dir / "left").string(),
                                      (pair_dir / "right").string(), options);
    ASSERT_TRUE(source.ok()) << source.error().message;
    auto capture = (*source)->capture(VehicleState{});
    ASSERT_TRUE(capture.ok()) << capture.error().message;
    const PointCloud& cloud = capture->cloud;
    cv::Mat rgb(int(cloud.image.height), int(cloud.image.width), CV_8UC3,
                const_cast<std::uint8_t*>(cloud.image.rgb.data()));
    cv::Mat grey;
    cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
    auto corners = find_chessboard_corners(grey, {9, 6});
    ASSERT_TRUE(corners) << "board not found in the rectified left image of pair " << id;
    const Planarity p = board_planarity(cloud, board_mask(corners->corners, {9, 6}, grey.size()));
    std::printf(
        "pair %s: board at %.3f m (%.3f-%.3f), %.0f %% of its pixels with points; plane RMS "
        "%.2f mm, %.2f mm over the %.1f %% within 1 cm\n",
        id.c_str(), p.distance_m, near_m, far_m, 100 * p.coverage, 1e3 * p.rms_m,
        1e3 * p.inlier_rms_m, 100 * p.inlier_share);
    EXPECT_GT(p.coverage, 0.5) << "pair " << id;  // the squares' flat insides: holes
    EXPECT_GT(p.inlier_share, 0.97) << "pair " << id;
    EXPECT_LT(p.inlier_rms_m, 0.0032) << "pair " << id;  // the worst measured: 3.0 mm
    EXPECT_NEAR(p.distance_m, 0.5 * (near_m + far_m), 0.1 * far_m) << "pair " << id;
    sum_sq += p.inlier_rms_m * p.inlier_rms_m;
    under_2mm += p.inlier_rms_m < 0.002;

    // The same pair through the same path, with the matcher suited to a
    // chessboard's flat squares (the console's --stereo-settings chessboard:
    // all eight paths, a large window, strong smoothing): what is left is
    // the calibration's own error.
    auto settings = parse_stereo_settings("chessboard");
    ASSERT_TRUE(settings.ok());
    CameraStereoOptions chessboard = camera_stereo_options(*settings);
    chessboard.min_depth_m = options.min_depth_m;
    chessboard.max_depth_m = options.max_depth_m;
    auto smooth_source = open_stereo_cameras(rig.string(), (pair_dir / "left").string(),
                                             (pair_dir / "right").string(), chessboard);
    ASSERT_TRUE(smooth_source.ok()) << smooth_source.error().message;
    auto smooth_capture = (*smooth_source)->capture(VehicleState{});
    ASSERT_TRUE(smooth_capture.ok()) << smooth_capture.error().message;
    const PointCloud& smooth_cloud = smooth_capture->cloud;
    const Planarity s =
        board_planarity(smooth_cloud, board_mask(corners->corners, {9, 6}, grey.size()));
    std::printf("         chessboard matcher: plane RMS %.2f mm (%.1f %% within 1 cm)\n",
                1e3 * s.rms_m, 100 * s.inlier_share);
    EXPECT_LT(s.rms_m, 0.002) << "pair " << id;  // must reach; the worst measured: 1.3 mm
    smooth_worst_m = std::max(smooth_worst_m, s.rms_m);
  }
  const double pooled_m = std::sqrt(sum_sq / double(testing::opencv_calibration_ids().size()));
  std::printf(
      "mission matcher: pooled plane RMS %.2f mm, %d of 13 boards within 2 mm; chessboard "
      "matcher: worst %.2f mm\n",
      1e3 * pooled_m, under_2mm, 1e3 * smooth_worst_m);
  RecordProperty("pooled_plane_rms_mm", std::to_string(1e3 * pooled_m));
  EXPECT_LT(pooled_m, 0.0025);  // measured 2.3 mm
}

TEST_F(CalibratedCapture, GlobPairsByWildcardPartAndReportsWhatIsNotUsed) {
  if (const std::string m = testing::missing_opencv_doc_files(testing::opencv_calibration_files());
      !m.empty())
    GTEST_SKIP() << m;
  const std::string data = testing::opencv_doc_data_dir();
  fs::create_directories(dir_ / "set");
  for (const char* id : {"01", "02", "03", "04"})
    fs::copy_file(data + "/left" + id + ".jpg", dir_ / "set" / ("left" + std::string(id) + ".jpg"));
  for (const char* id : {"01", "02", "03"})
    fs::copy_file(data + "/right" + id + ".jpg",
                  dir_ / "set" / ("right" + std::string(id) + ".jpg"));
  // A pair without a board: reported, not used.
  fs::copy_file(data + "/left.jpg", dir_ / "set" / "left_x.jpg");
  fs::copy_file(data + "/right.jpg", dir_ / "set" / "right_x.jpg");
  const std::string set = (dir_ / "set").string();
  const testing::CliRun r = run("calibrate-stereo --left '" + set + "/left*.jpg' --right '" + set +
                                "/right*.jpg' --square-m 0.025 --json " + set + "/figures.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(testing::slurp(set + "/figures.json"))["images_used"], 3);
  EXPECT_NE(r.out.find("left04.jpg has no partner image: not used"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("left_x.jpg: board NOT found"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not used: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[ 4/4]"), std::string::npos) << "a line per pair: " << r.out;
  // With --json - stdout is the JSON alone.
  const testing::CliRun json_only =
      run("calibrate-stereo --left '" + set + "/left0[123].jpg' " + "--right '" + set +
          "/right0[123].jpg' --square-m 0.025 --json -");
  ASSERT_EQ(json_only.status, 0) << json_only.err;
  EXPECT_EQ(nlohmann::json::parse(json_only.out)["images_used"], 3) << json_only.out;
}

TEST_F(CalibratedCapture, BadInputIsOneLineNamingWhatIsWrong) {
  struct Case {
    std::string args, message;
  };
  const std::string d = dir_.string();
  write("empty.xml",
        "<?xml version=\"1.0\"?>\n<opencv_storage>\n<imagelist></imagelist>\n</opencv_storage>\n");
  write(
      "odd.xml",
      "<?xml "
      "version=\"1.0\"?>\n<opencv_storage>\n<imagelist>\"a.jpg\"</imagelist>\n</opencv_storage>\n");
  const Case cases[] = {
      {"--square-m 0.025", "give the images"},
      {"--left '" + d + "/l*.png' --right '" + d + "/r*.png' --square-m 0.025", "no file matches"},
      {"--list " + d + "/none.xml --square-m 0.025", "none.xml"},
      {"--list " + d + "/empty.xml --square-m 0.025", "'imagelist'"},
      {"--list " + d + "/odd.xml --square-m 0.025", "alternate left and right"},
      {"--list " + d + "/odd.xml --board 9by6 --square-m 0.025", "--board '9by6'"},
      {"--list " + d + "/odd.xml --square-m -1", "--square-m"},
      {"--list " + d + "/odd.xml --square-m nan", "--square-m"},
      {"--list " + d + "/odd.xml --square-m 0.025 --outlier-factor inf", "--outlier-factor"},
      {"--list " + d + "/odd.xml --square-m 0.025 --out " + d, "not a regular file"},
  };
  for (const Case& c : cases) {
    const testing::CliRun r = run("calibrate-stereo " + c.args);
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << ": " << r.err;
  }
}

}  // namespace
}  // namespace nadir
