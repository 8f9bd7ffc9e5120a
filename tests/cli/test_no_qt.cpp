// The binaries must not load Qt: only the OpenCV modules in use are linked
// (highgui would drag Qt in). Checks every executable in build/bin with ldd.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace {

std::string run(const std::string& command) {
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return output;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), int(buffer.size()), pipe)) output += buffer.data();
  pclose(pipe);
  return output;
}

TEST(Binaries, NoneLoadsQtOrHighgui) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(NADIR_BIN_DIR)) {
    if (!entry.is_regular_file()) continue;
    const std::string libs = run("ldd '" + entry.path().string() + "' 2>&1");
    EXPECT_EQ(libs.find("libQt"), std::string::npos) << entry.path() << " loads Qt:\n" << libs;
    EXPECT_EQ(libs.find("opencv_highgui"), std::string::npos) << entry.path() << " loads highgui";
    // ldd really ran and listed libraries (not "not a dynamic executable").
    EXPECT_NE(libs.find("libstdc++"), std::string::npos) << entry.path() << ": ldd said\n" << libs;
    ++checked;
  }
  EXPECT_GE(checked, 1) << "no binaries found in " << NADIR_BIN_DIR;
}

}  // namespace
