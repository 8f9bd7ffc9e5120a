// The real stereo data Debian's opencv-doc package ships (a chessboard
// calibration set and the Middlebury Aloe pair), for the tests that need
// real images; they skip, saying so, when the package is not installed.
#pragma once

#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "engine/image/image_io.h"

namespace nadir::testing {

inline const char* opencv_doc_data_dir() { return "/usr/share/doc/opencv-doc/examples/data"; }

// "" when every file is there, else a message for GTEST_SKIP.
inline std::string missing_opencv_doc_files(const std::vector<std::string>& names) {
  for (const std::string& n : names) {
    const std::filesystem::path p = std::filesystem::path(opencv_doc_data_dir()) / n;
    if (!std::filesystem::exists(p))
      return p.string() + " is missing: install the Debian package opencv-doc (./dev.sh deps)";
  }
  return "";
}

// The 13 pairs of OpenCV's stereo_calib.xml (there is no left10/right10).
inline std::vector<std::string> opencv_calibration_ids() {
  return {"01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14"};
}

inline std::vector<std::string> opencv_calibration_files() {
  std::vector<std::string> files;
  for (const std::string& id : opencv_calibration_ids()) {
    files.push_back("left" + id + ".jpg");
    files.push_back("right" + id + ".jpg");
  }
  return files;
}

// One file of the set, decoded as the commands decode it; empty if unreadable.
inline cv::Mat read_opencv_doc_image(const std::string& name, ImageColor color = ImageColor::Bgr) {
  auto decoded = read_image(std::string(opencv_doc_data_dir()) + "/" + name, color);
  return decoded ? decoded->image : cv::Mat();
}

}  // namespace nadir::testing
