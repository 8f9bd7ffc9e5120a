// Issue 14's startup: the binaries load only what they use. OpenCV's
// imgcodecs (and with it GDAL, GDCM, OpenEXR, ...) is linked by none of them;
// images go through engine/image (libpng, libjpeg-turbo). Checked on the
// libraries each process really initialises (LD_DEBUG=files), for `--help`
// and for `analyze` of a PLY file, and with ldd for every binary.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include "engine/cloud/cloud_file.h"
#include "tests/support/cli_test.h"
#include "tests/support/synthetic_cloud.h"

namespace nadir {
namespace {

std::string capture(const std::string& command) {
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return output;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), int(buffer.size()), pipe)) output += buffer.data();
  pclose(pipe);
  return output;
}

// The shared objects the dynamic loader initialised for `args`.
std::set<std::string> loaded_libraries(const std::string& args) {
  const std::string log = capture("LD_DEBUG=files " + std::string(NADIR_BIN_DIR) + "/nadir-cli " +
                                  args + " 2>&1 >/dev/null");
  std::set<std::string> libs;
  std::size_t at = 0;
  while ((at = log.find("calling init: ", at)) != std::string::npos) {
    at += 14;
    const std::size_t end = log.find('\n', at);
    libs.insert(log.substr(at, end - at));
  }
  return libs;
}

const char* const kHeavy[] = {"gdal",      "gdcm",          "opencv_imgcodecs", "OpenEXR",
                              "libIlmImf", "openjp2",       "libdc1394",        "libavcodec",
                              "libQt",     "opencv_highgui"};

void expect_light(const std::set<std::string>& libs, const std::string& what) {
  ASSERT_FALSE(libs.empty()) << what << ": LD_DEBUG listed nothing";
  for (const std::string& lib : libs)
    for (const char* heavy : kHeavy)
      EXPECT_EQ(lib.find(heavy), std::string::npos) << what << " loads " << lib;
  // Today 30-40 (OpenCV core's BLAS/LAPACK/X11 chain included); imgcodecs
  // alone brought the count to 144.
  EXPECT_LT(libs.size(), 60u) << what << " loads " << libs.size() << " libraries";
}

class SharedLibraries : public testing::CliTest {};

TEST_F(SharedLibraries, HelpAndAnalyzeLoadNoHeavyCodecs) {
  expect_light(loaded_libraries("--help"), "nadir-cli --help");
  const std::string ply = (dir_ / "flat.ply").string();
  ASSERT_TRUE(save_cloud(ply, testing::make_synthetic_cloud(testing::SyntheticScene{})).ok());
  const auto analyze = loaded_libraries("analyze " + ply);
  expect_light(analyze, "nadir-cli analyze");
  bool png = false;
  for (const std::string& lib : analyze) png |= lib.find("libpng") != std::string::npos;
  EXPECT_TRUE(png) << "the overlay's PNG encoder is libpng";
}

TEST_F(SharedLibraries, NoBinaryLinksImgcodecs) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(NADIR_BIN_DIR)) {
    if (!entry.is_regular_file()) continue;
    const std::string libs = capture("ldd '" + entry.path().string() + "' 2>&1");
    if (libs.find("libstdc++") == std::string::npos) continue;  // not one of ours
    for (const char* heavy : kHeavy)
      EXPECT_EQ(libs.find(heavy), std::string::npos) << entry.path() << " links " << heavy;
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

}  // namespace
}  // namespace nadir
