// nadir's command line (defaults, values, bad arguments exit 2) and the default archive path.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ui/console_options.h"
#include "ui/settings_panel.h"

namespace nadir::ui {
namespace {

struct Parsed {
  std::optional<ConsoleOptions> options;
  int exit_code = -1;
  std::string output;  // what was printed (stdout and stderr)
};

Parsed parse(std::vector<std::string> args) {
  args.insert(args.begin(), "nadir");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  Parsed p;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  p.options = parse_console_options(int(argv.size()), argv.data(), p.exit_code);
  p.output = ::testing::internal::GetCapturedStdout();
  p.output += ::testing::internal::GetCapturedStderr();
  return p;
}

TEST(ConsoleOptions, Defaults) {
  const Parsed p = parse({});
  ASSERT_TRUE(p.options);
  EXPECT_EQ(p.options->scene, "mission_default");
  EXPECT_EQ(p.options->seed, 1u);
  EXPECT_EQ(p.options->db_path, "");
  EXPECT_EQ(p.options->operator_name, "operator");
  EXPECT_EQ(p.options->replay_db, "");
  EXPECT_EQ(p.options->replay_mission, -1);
  EXPECT_EQ(p.options->replay_at_s, 0);
  EXPECT_EQ(p.options->frames, 0);
  EXPECT_EQ(p.options->width, 1600);
  EXPECT_EQ(p.options->height, 900);
  EXPECT_EQ(p.output, "");
}

TEST(ConsoleOptions, Vehicle) {
  EXPECT_EQ(parse({}).options->vehicle, "");
  const Parsed p = parse({"--vehicle", "udp://0.0.0.0:14550"});
  ASSERT_TRUE(p.options) << p.output;
  EXPECT_EQ(p.options->vehicle, "udp://0.0.0.0:14550");
  EXPECT_TRUE(parse({"--vehicle", "udpout://192.168.4.1:14550"}).options);
  const Parsed bad = parse({"--vehicle", "serial:/dev/ttyUSB0"});
  EXPECT_FALSE(bad.options);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("udp://HOST:PORT"), std::string::npos) << bad.output;
}

TEST(ConsoleOptions, Values) {
  const Parsed p =
      parse({"--scene", "ridge", "--seed", "18446744073709551615", "--db", "/tmp/x/missions.db",
             "--operator", "Ana Lima", "--frames", "30", "--width", "1280", "--height", "720"});
  ASSERT_TRUE(p.options) << p.output;
  EXPECT_EQ(p.options->scene, "ridge");
  EXPECT_EQ(p.options->seed, 18446744073709551615u);
  EXPECT_EQ(p.options->db_path, "/tmp/x/missions.db");
  EXPECT_EQ(p.options->operator_name, "Ana Lima");
  EXPECT_EQ(p.options->frames, 30);
  EXPECT_EQ(p.options->width, 1280);
  EXPECT_EQ(p.options->height, 720);
}

TEST(ConsoleOptions, EqualsForm) {
  const Parsed p = parse({"--seed=42", "--scene=flat.json"});
  ASSERT_TRUE(p.options) << p.output;
  EXPECT_EQ(p.options->seed, 42u);
  EXPECT_EQ(p.options->scene, "flat.json");
}

TEST(ConsoleOptions, Replay) {
  // --replay needs an existing archive; any existing file passes the parser.
  const std::string archive = std::string(NADIR_SOURCE_DIR) + "/CMakeLists.txt";
  const Parsed p = parse({"--replay", archive, "--mission", "3", "--at", "12.5"});
  ASSERT_TRUE(p.options) << p.output;
  EXPECT_EQ(p.options->replay_db, archive);
  EXPECT_EQ(p.options->replay_mission, 3);
  EXPECT_DOUBLE_EQ(p.options->replay_at_s, 12.5);
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--replay", "/nonexistent/missions.db"},
           {"--replay", archive, "--mission", "0"},
           {"--replay", archive, "--mission", "x"},
           {"--replay", archive, "--mission", "2", "--at", "-1"}}) {
    const Parsed bad = parse(args);
    SCOPED_TRACE(args.back());
    EXPECT_FALSE(bad.options);
    EXPECT_EQ(bad.exit_code, 2);
  }
}

TEST(ConsoleOptions, HelpExitsZero) {
  const Parsed p = parse({"--help"});
  EXPECT_FALSE(p.options);
  EXPECT_EQ(p.exit_code, 0);
  EXPECT_NE(p.output.find("--scene"), std::string::npos);
  EXPECT_NE(p.output.find("--db"), std::string::npos);
  EXPECT_NE(p.output.find("--replay"), std::string::npos);
}

TEST(ConsoleOptions, BadArgumentsExitTwo) {
  const std::vector<std::vector<std::string>> bad = {
      {"--seed", "abc"},  {"--seed"},          {"--bogus"},
      {"--width", "100"}, {"--height", "100"}, {"--width", "99999"},
      {"--frames", "-1"}, {"stray"},           {"--scene"},
      {"--db"},           {"--operator"},      {"--seed", "1.5"},
  };
  for (const auto& args : bad) {
    const Parsed p = parse(args);
    SCOPED_TRACE(args[0] + (args.size() > 1 ? " " + args[1] : ""));
    EXPECT_FALSE(p.options);
    EXPECT_EQ(p.exit_code, 2);
    EXPECT_FALSE(p.output.empty()) << "no message printed";
  }
}

TEST(ConsoleOptions, SizeLimitsAreInclusive) {
  const Parsed small = parse({"--width", "320", "--height", "240"});
  ASSERT_TRUE(small.options) << small.output;
  EXPECT_EQ(small.options->width, 320);
  EXPECT_EQ(small.options->height, 240);
  const Parsed large = parse({"--width", "8192", "--height", "8192"});
  ASSERT_TRUE(large.options) << large.output;
  EXPECT_EQ(large.options->width, 8192);
}

TEST(ConsoleOptions, DefaultArchivePath) {
  EXPECT_EQ(default_archive_path("/data/xdg", "/home/ana"), "/data/xdg/nadir/missions.db");
  EXPECT_EQ(default_archive_path("/data/xdg", nullptr), "/data/xdg/nadir/missions.db");
  EXPECT_EQ(default_archive_path(nullptr, "/home/ana"), "/home/ana/.local/share/nadir/missions.db");
  EXPECT_EQ(default_archive_path("", "/home/ana"), "/home/ana/.local/share/nadir/missions.db");
  EXPECT_EQ(default_archive_path(nullptr, nullptr), "missions.db");
  EXPECT_EQ(default_archive_path("", ""), "missions.db");
}

}  // namespace
}  // namespace nadir::ui

namespace nadir::ui {
namespace {

TEST(ConsoleOptions, StereoSettingsGoWithARigAndAreChecked) {
  EXPECT_EQ(parse({}).options->stereo_settings, "chosen");
  const std::vector<std::string> rig = {"--stereo-calib", "rig.yaml", "--left", "l",
                                        "--right",        "r"};
  std::vector<std::string> args = rig;
  args.insert(args.end(), {"--stereo-settings", "chessboard;near=0.3;far=0.5"});
  const Parsed p = parse(args);
  ASSERT_TRUE(p.options) << p.output;
  EXPECT_EQ(p.options->stereo_settings, "chessboard;near=0.3;far=0.5");

  args = rig;
  args.insert(args.end(), {"--stereo-settings", "mode=9path"});
  const Parsed bad = parse(args);
  EXPECT_FALSE(bad.options);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("mode must be 5path, 3way, 8path or 4path"), std::string::npos)
      << bad.output;
  const Parsed alone = parse({"--stereo-settings", "chessboard"});
  EXPECT_FALSE(alone.options) << "without a rig it would do nothing";
  EXPECT_EQ(alone.exit_code, 2);
}

TEST(DefaultSettingsPath, PrefersXdgThenHome) {
  EXPECT_EQ(default_settings_path("/x", "/h"), "/x/nadir/analysis.json");
  EXPECT_EQ(default_settings_path("", "/h"), "/h/.config/nadir/analysis.json");
  EXPECT_EQ(default_settings_path(nullptr, nullptr), "nadir-analysis.json");
}

}  // namespace
}  // namespace nadir::ui
