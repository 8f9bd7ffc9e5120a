// Issue 13, item 13: the console checks the display before it touches the
// archive, and says so in one line when it cannot open a window.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>

#include "tests/cli/bad_input_test.h"

namespace nadir {
namespace {

namespace fs = std::filesystem;

class ConsoleDisplay : public testing::BadInputTest {
 protected:
  testing::CliRun run_console(const std::string& env) {
    const fs::path bin = fs::path(NADIR_BIN_DIR) / "nadir";
    if (!fs::exists(bin)) {
      ADD_FAILURE() << bin << " is missing: build the nadir target";
    }
    const auto out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = "env -u WAYLAND_DISPLAY " + env + " timeout -k 2 60 " +
                                bin.string() + " --db " + (dir_ / "sub" / "m.db").string() + " >" +
                                out.string() + " 2>" + err.string() + " </dev/null";
    const int raw = std::system(command.c_str());
    testing::CliRun r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = testing::slurp(out);
    r.err = testing::slurp(err);
    return r;
  }
};

TEST_F(ConsoleDisplay, UnreachableDisplayIsOneLineAndNoArchive) {
  // Display 987 has no server: GLFW fails to connect.
  const testing::CliRun r = run_console("DISPLAY=:987");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(testing::count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("no display available"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nadir-cli mission"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "sub")) << "the archive's directory was created";
}

TEST_F(ConsoleDisplay, NoDisplayVariableIsOneLineAndNoArchive) {
  const testing::CliRun r = run_console("-u DISPLAY");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(testing::count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("DISPLAY is not set"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "sub"));
}

}  // namespace
}  // namespace nadir
