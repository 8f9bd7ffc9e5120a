// Stereo calibration files: OpenCV YAML through cv::FileStorage, checked on
// load so a bad file fails here with its name and not deep inside the matcher.
#include "engine/stereo/stereo_calibration.h"

#include <cmath>
#include <opencv2/core/persistence.hpp>

#include "engine/common/file_bytes.h"

namespace nadir {
namespace {

// Calibration files are a few kilobytes; anything far bigger is not one.
constexpr std::uint64_t kMaxCalibrationBytes = 1u << 20;
// Row/column indices of a cloud are 16-bit.
constexpr int kMaxImageSidePx = 65535;

std::string size_text(const cv::Mat& m) {
  return std::to_string(m.rows) + "x" + std::to_string(m.cols);
}

// OpenCV 4.6 raises YAML syntax errors with the reason in e.func as
// "(<line>): <reason>"; turn that into "line <n>: <reason>".
std::string describe(const cv::Exception& e) {
  if (e.code == cv::Error::StsParseError && e.func.size() > 3 && e.func[0] == '(') {
    const std::size_t close = e.func.find("): ");
    if (close != std::string::npos)
      return "line " + e.func.substr(1, close - 1) + ": " + e.func.substr(close + 3);
  }
  return e.err;
}

bool all_finite(const cv::Mat& m) { return cv::checkRange(m, true, nullptr, -1e12, 1e12); }

// Reads one matrix key as CV_64F, or says which key is missing or not a matrix.
Expected<cv::Mat> read_matrix(const cv::FileStorage& fs, const char* key,
                              const std::string& where) {
  const cv::FileNode node = fs[key];
  if (node.empty() || node.isNone()) return Error{where + ": missing key '" + key + "'"};
  if (!node.isMap()) return Error{where + ": key '" + key + "' is not an opencv-matrix"};
  const cv::FileNode rows = node["rows"], cols = node["cols"], data = node["data"];
  if (!rows.isInt() || !cols.isInt() || !data.isSeq() || !node["dt"].isString())
    return Error{where + ": key '" + key + "' is not an opencv-matrix"};
  // Checked here because OpenCV asserts on it with an unreadable message.
  const long long expected_values = static_cast<long long>(int(rows)) * int(cols);
  if (int(rows) < 0 || int(cols) < 0 || expected_values != static_cast<long long>(data.size()))
    return Error{where + ": key '" + key + "' is " + std::to_string(int(rows)) + "x" +
                 std::to_string(int(cols)) + " but has " + std::to_string(data.size()) + " values"};
  cv::Mat m;
  node >> m;
  if (m.empty()) return Error{where + ": key '" + key + "' is an empty matrix"};
  if (m.channels() != 1)
    return Error{where + ": key '" + key + "' has " + std::to_string(m.channels()) +
                 " channels, expected 1"};
  cv::Mat m64;
  m.convertTo(m64, CV_64F);
  return m64;
}

Expected<int> read_int(const cv::FileStorage& fs, const char* key, const std::string& where) {
  const cv::FileNode node = fs[key];
  if (node.empty() || node.isNone()) return Error{where + ": missing key '" + key + "'"};
  if (!node.isInt()) return Error{where + ": key '" + key + "' is not an integer"};
  return static_cast<int>(node);
}

Status check_camera_matrix(const cv::Mat& K, const char* key, const std::string& where) {
  if (K.rows != 3 || K.cols != 3)
    return Error{where + ": " + key + " is " + size_text(K) + ", expected 3x3"};
  if (!all_finite(K)) return Error{where + ": " + key + " has non-finite values"};
  if (!(K.at<double>(0, 0) > 0 && K.at<double>(1, 1) > 0))
    return Error{where + ": " + key + " has a non-positive focal length"};
  if (K.at<double>(2, 0) != 0 || K.at<double>(2, 1) != 0 || K.at<double>(2, 2) != 1)
    return Error{where + ": " + key + " last row is not (0 0 1)"};
  return Ok{};
}

Status check_distortion(const cv::Mat& D, const char* key, const std::string& where) {
  const int n = static_cast<int>(D.total());
  const bool vector_shape = D.rows == 1 || D.cols == 1;
  if (!vector_shape || (n != 4 && n != 5 && n != 8 && n != 12 && n != 14))
    return Error{where + ": " + key + " is " + size_text(D) +
                 ", expected 1xN with N = 4, 5, 8, 12 or 14"};
  if (!all_finite(D)) return Error{where + ": " + key + " has non-finite values"};
  return Ok{};
}

}  // namespace

double StereoCalibration::baseline_m() const { return T.empty() ? 0.0 : cv::norm(T); }

StereoCalibration make_ideal_stereo_rig(int width_px, int height_px, double hfov_deg,
                                        double baseline_m) {
  StereoCalibration calib;
  const double f_px = 0.5 * width_px / std::tan(0.5 * hfov_deg * CV_PI / 180.0);
  calib.K1 = (cv::Mat_<double>(3, 3) << f_px, 0, 0.5 * (width_px - 1), 0, f_px,
              0.5 * (height_px - 1), 0, 0, 1);
  calib.K2 = calib.K1.clone();
  calib.D1 = cv::Mat::zeros(1, 5, CV_64F);
  calib.D2 = cv::Mat::zeros(1, 5, CV_64F);
  calib.R = cv::Mat::eye(3, 3, CV_64F);
  // X_right = X_left + T: a point straight ahead of the left camera lies at
  // -baseline along the right camera's x axis.
  calib.T = (cv::Mat_<double>(3, 1) << -baseline_m, 0, 0);
  calib.image_size = cv::Size(width_px, height_px);
  return calib;
}

StereoCalibration make_rectified_stereo_rig(cv::Size size, double f_px, double baseline_m,
                                            double cx_px, double cy_px) {
  StereoCalibration calib = make_ideal_stereo_rig(size.width, size.height, 60, baseline_m);
  calib.K1 = (cv::Mat_<double>(3, 3) << f_px, 0, cx_px, 0, f_px, cy_px, 0, 0, 1);
  calib.K2 = calib.K1.clone();
  return calib;
}

Status validate_stereo_calibration(const StereoCalibration& calib, const std::string& where) {
  const int w = calib.image_size.width, h = calib.image_size.height;
  if (w <= 0 || h <= 0 || w > kMaxImageSidePx || h > kMaxImageSidePx)
    return Error{where + ": image size " + std::to_string(w) + "x" + std::to_string(h) +
                 " is outside 1..65535"};
  if (Status s = check_camera_matrix(calib.K1, "K1", where); !s) return s;
  if (Status s = check_camera_matrix(calib.K2, "K2", where); !s) return s;
  if (Status s = check_distortion(calib.D1, "D1", where); !s) return s;
  if (Status s = check_distortion(calib.D2, "D2", where); !s) return s;
  if (calib.R.rows != 3 || calib.R.cols != 3)
    return Error{where + ": R is " + size_text(calib.R) + ", expected 3x3"};
  if (!all_finite(calib.R)) return Error{where + ": R has non-finite values"};
  // A calibration tool writes a rotation to ~1e-9; 1e-3 tolerates hand-made
  // files with rounded decimals.
  const cv::Mat RtR = calib.R.t() * calib.R;
  if (cv::norm(RtR, cv::Mat::eye(3, 3, CV_64F), cv::NORM_INF) > 1e-3 ||
      std::abs(cv::determinant(calib.R) - 1.0) > 1e-3)
    return Error{where + ": R is not a rotation matrix"};
  if (calib.T.total() != 3 || (calib.T.rows != 1 && calib.T.cols != 1))
    return Error{where + ": T is " + size_text(calib.T) + ", expected 3x1"};
  if (!all_finite(calib.T)) return Error{where + ": T has non-finite values"};
  if (!(calib.baseline_m() > 0)) return Error{where + ": T is zero (no baseline)"};
  return Ok{};
}

Expected<StereoCalibration> load_stereo_calibration(const std::string& path) {
  Expected<std::string> bytes = read_file_bytes(path, kMaxCalibrationBytes);
  if (!bytes) return bytes.error();
  if (bytes->empty()) return Error{path + ": file is empty"};
  try {
    cv::FileStorage fs(*bytes, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!fs.isOpened()) return Error{path + ": not an OpenCV YAML/XML/JSON file"};
    if (!fs.root().isMap()) return Error{path + ": top level is not a map of keys"};
    StereoCalibration calib;
    Expected<int> width = read_int(fs, "image_width", path);
    if (!width) return width.error();
    Expected<int> height = read_int(fs, "image_height", path);
    if (!height) return height.error();
    calib.image_size = cv::Size(*width, *height);
    const std::pair<const char*, cv::Mat*> keys[] = {{"K1", &calib.K1}, {"D1", &calib.D1},
                                                     {"K2", &calib.K2}, {"D2", &calib.D2},
                                                     {"R", &calib.R},   {"T", &calib.T}};
    for (const auto& [key, mat] : keys) {
      Expected<cv::Mat> m = read_matrix(fs, key, path);
      if (!m) return m.error();
      *mat = *m;
    }
    // Normalise the vector shapes so callers can rely on them.
    calib.D1 = calib.D1.reshape(1, 1);
    calib.D2 = calib.D2.reshape(1, 1);
    if (calib.T.total() == 3) calib.T = calib.T.reshape(1, 3);
    const cv::FileNode comment = fs["comment"];
    if (comment.isString()) calib.comment = static_cast<std::string>(comment);
    if (Status s = validate_stereo_calibration(calib, path); !s) return s.error();
    return calib;
  } catch (const cv::Exception& e) {
    // FileStorage reports parse errors as exceptions.
    return Error{path + ": cannot parse: " + describe(e)};
  }
}

Status save_stereo_calibration(const std::string& path, const StereoCalibration& calib) {
  if (Status s = validate_stereo_calibration(calib, path); !s) return s;
  std::string text;
  try {
    // ".yaml" picks the format; MEMORY lets the bytes go through the atomic writer.
    cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    if (!calib.comment.empty()) fs << "comment" << calib.comment;
    fs << "image_width" << calib.image_size.width;
    fs << "image_height" << calib.image_size.height;
    fs << "K1" << calib.K1 << "D1" << calib.D1;
    fs << "K2" << calib.K2 << "D2" << calib.D2;
    fs << "R" << calib.R << "T" << calib.T;
    text = fs.releaseAndGetString();
  } catch (const cv::Exception& e) {
    return Error{path + ": cannot encode calibration: " + e.err};
  }
  return write_file_atomically(path, text);
}

}  // namespace nadir
