// Issue 13, items 4, 6, 8, 9, 10 and 12 as a user meets them: every bad path,
// parameter and flag is exit 2 and exactly one line on stderr naming what is
// wrong, at once (no hang on a FIFO), with nothing on stdout before it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/cloud/cloud_file.h"
#include "tests/cli/bad_input_test.h"
#include "tests/support/synthetic_cloud.h"

namespace nadir {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::count_lines;

class BadInput : public testing::BadInputTest {
 protected:
  std::string cloud() {
    const std::string path = (dir_ / "flat.ply").string();
    if (!fs::exists(path)) {
      EXPECT_TRUE(save_cloud(path, testing::make_synthetic_cloud(testing::SyntheticScene{})).ok());
    }
    return path;
  }
  std::string params(const std::string& json) { return write("p.json", json).string(); }

  // Exit 2, one line, naming `what`, nothing on stdout.
  void expect_refused(const CliRun& r, const std::string& what, const std::string& why = "") {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << "expected '" << what << "' in: " << r.err;
    if (!why.empty()) {
      EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
    }
    EXPECT_EQ(r.err.rfind("nadir-cli: ", 0), 0u) << r.err;
    EXPECT_TRUE(r.out.empty()) << "report before the error: " << r.out;
  }
};

// Item 4: outputs go only onto a regular file or a new path.
TEST_F(BadInput, OutputsRefuseDevicesFifosAndDirectories) {
  const std::string in = cloud();
  expect_refused(run_limited("analyze " + in + " --json /dev/null"), "/dev/null",
                 "is a character device");
  EXPECT_TRUE(is_char_device("/dev/null")) << "/dev/null was replaced";
  const std::string pipe = fifo("overlay.png");
  expect_refused(run_limited("analyze " + in + " --overlay " + pipe), pipe, "is a FIFO");
  EXPECT_TRUE(is_fifo(pipe));
  expect_refused(run_limited("analyze " + in + " --json " + dir_.string()), dir_.string(),
                 "is a directory");
  const std::string ply = fifo("out.ply");
  expect_refused(run_limited("stereo a.png b.png --calib c.yaml --out " + ply), ply, "is a FIFO");
  expect_refused(run_limited("compare " + in + " " + in + " --json /dev/zero"), "/dev/zero");
  expect_refused(run_limited("camera-sizing --json " + fifo("sizing.json")), "sizing.json");
  // A regular file is replaced, atomically.
  const std::string old = write("old.json", "old").string();
  const CliRun ok = run_limited("analyze " + in + " --json " + old);
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(nlohmann::json::accept(testing::slurp(old)));
  EXPECT_FALSE(fs::exists(old + ".tmp"));
}

// Item 6: only regular files are read; a FIFO is an error at once.
TEST_F(BadInput, InputsMustBeRegularFiles) {
  const std::string pipe = fifo("in.ply");
  expect_refused(run_limited("analyze " + pipe), pipe, "is a FIFO");
  expect_refused(run_limited("analyze /dev/zero"), "/dev/zero", "is a character device");
  expect_refused(run_limited("analyze " + dir_.string()), dir_.string(), "is a directory");
  expect_refused(run_limited("analyze " + cloud() + " --params " + pipe), pipe, "FIFO");
  expect_refused(run_limited("compare " + cloud() + " " + pipe), pipe, "FIFO");
  const std::string calib =
      std::string(NADIR_SOURCE_DIR) + "/assets/calibration/sim_stereo_640x480.yaml";
  expect_refused(run_limited("stereo " + pipe + " " + pipe + " --calib " + calib), pipe, "FIFO");
  expect_refused(run_limited("stereo a.png b.png --calib " + pipe), pipe, "FIFO");
  expect_refused(run_limited("track " + pipe), pipe, "FIFO");
  expect_refused(run_limited("track /dev/null"), "/dev/null", "character device");
  const std::string scene = fifo("scene.json");
  expect_refused(run_limited("sim-capture --scene " + scene + " --out " + (dir_ / "cap").string()),
                 scene, "FIFO");
  expect_refused(run_limited("missions --db " + pipe), pipe, "FIFO");
  expect_refused(run_limited("replay --db " + pipe + " --mission 1"), pipe, "FIFO");
  expect_refused(run_limited("verify --db " + pipe), pipe, "FIFO");
  expect_refused(run_limited("mission --sim --auto --db " + pipe), pipe, "FIFO");
  expect_refused(run_limited("missions --db " + (dir_ / "none.db").string()), "none.db",
                 "No such file");
  EXPECT_FALSE(fs::exists(dir_ / "none.db")) << "a reader must not create the archive";
}

// Items 8 and 9: --params values are checked for finiteness, range and
// integer overflow, with limits that bound memory.
TEST_F(BadInput, ParameterFilesAreCheckedWithTheValueNamed) {
  const std::string in = cloud();
  expect_refused(run_limited("analyze " + in + " --params " +
                             params(R"({"terrain": {"max_border_dropoff_m": 1e400}})")),
                 "p.json", "not valid JSON");
  expect_refused(run_limited("analyze " + in + " --params " +
                             params(R"({"cables": {"max_cable_width_m": -0.5}})")),
                 "cables.max_cable_width_m: -0.5 is outside (0, 10]");
  expect_refused(run_limited("analyze " + in + " --params " +
                             params(R"({"terrain": {"grid_rows": 4294967297}})")),
                 "terrain.grid_rows: 4294967297 does not fit an integer");
  expect_refused(
      run_limited("analyze " + in + " --params " + params(R"({"terrain": {"grid_cols": -3}})")),
      "terrain.grid_cols: -3 is outside 1..640");
  // Each in range, together a 36 G-cell accumulator: refused, not bad_alloc.
  expect_refused(run_limited("analyze " + in + " --params " +
                             params(R"({"cables": {"theta_bins": 3600, "theta_subdivisions": 64,
                                        "rho_bins": 10000, "rho_subdivisions": 16}})")),
                 "p.json: cables.theta_bins x cables.theta_subdivisions");
  expect_refused(run_limited("analyze " + in + " --params " +
                             params(R"({"cables": {"theta_bins": 100, "theta_subdivisions": 64,
                                        "rho_bins": 10000, "rho_subdivisions": 16}})")),
                 "Hough cells");
  expect_refused(run_limited("analyze " + in + " --params " +
                             params(R"({"matching": {"tolerance_deg": -5}})")),
                 "matching.tolerance_deg: -5");
  // The largest accepted accumulator runs (bounded memory and time).
  const CliRun big = run_limited(
      "analyze " + in + " --json - --params " +
      params(R"({"cables": {"theta_bins": 900, "theta_subdivisions": 8, "rho_bins": 1000,
                 "rho_subdivisions": 2}})"));
  EXPECT_EQ(big.status, 0) << big.err;
}

// Item 10: every numeric flag refuses NaN, infinities and out-of-range values.
TEST_F(BadInput, NumericFlagsAreChecked) {
  const std::string in = cloud();
  for (const char* v : {"nan", "inf", "-inf", "1e999"})
    expect_refused(run_limited("compare " + in + " " + in + " --rotation-deg " + v),
                   "--rotation-deg");
  expect_refused(run_limited("compare " + in + " " + in + " --tolerance-deg -5"), "--tolerance-deg",
                 "-5 is outside [0, 90]");
  expect_refused(run_limited("sim-capture --yaw-deg nan --out " + (dir_ / "cap").string()),
                 "--yaw-deg", "not a finite number");
  EXPECT_FALSE(fs::exists(dir_ / "cap")) << "refused before any work";
  const std::string calib =
      std::string(NADIR_SOURCE_DIR) + "/assets/calibration/sim_stereo_640x480.yaml";
  expect_refused(run_limited("stereo a.png b.png --calib " + calib + " --num-disparities 100000"),
                 "--num-disparities", "100000 is outside 16..1024");
  // In range for the flag, too wide for a 640 px image.
  expect_refused(run_limited("stereo a.png b.png --calib " + calib + " --num-disparities 1024"),
                 "--num-disparities 1024", "image width of 640");
  expect_refused(run_limited("stereo a.png b.png --calib " + calib + " --block-size -1"),
                 "--block-size");
  expect_refused(run_limited("track x.png --hfov-deg 0"), "--hfov-deg");
  expect_refused(run_limited("track x.png --tag-size-m nan"), "--tag-size-m");
  expect_refused(run_limited("track x.png --threads 100000"), "--threads");
  expect_refused(run_limited("track x.png --decimate inf"), "--decimate");
  expect_refused(run_limited("camera-sizing --min-px -1"), "--min-px");
  expect_refused(run_limited("replay --db x.db --mission 1 --at nan"), "--at");
  expect_refused(run_limited("replay --db x.db --mission 0"), "--mission");
  expect_refused(run_limited("mission --sim --max-time-s inf"), "--max-time-s");
  expect_refused(run_limited("mission --sim --resume -4"), "--resume");
  expect_refused(run_limited("mission --sim --seed -1"), "--seed");
  expect_refused(run_limited("sim-capture --seed -1 --out x"), "--seed");
  expect_refused(run_limited("experiment-cables --seed 4294967296"), "--seed");
  EXPECT_FALSE(fs::exists(dir_ / "nadir")) << "a refused mission created the default archive";
  expect_refused(run_limited("experiment-cables --ground-distance-m nan"), "--ground-distance-m");
  expect_refused(run_limited("experiment-tracking-offsets --width 99999999999"), "--width");
  expect_refused(run_limited("experiment-tracking-range --jobs 0"), "--jobs");
}

// Item 8: a file name that is not UTF-8 is printed escaped and kept valid in
// the JSON.
TEST_F(BadInput, NonUtf8FileNamesArePrintedSafely) {
  const std::string name = (dir_ / "caf\xe9\x1b[31m.ply").string();
  ASSERT_TRUE(save_cloud(name, testing::make_synthetic_cloud(testing::SyntheticScene{})).ok());
  const CliRun r = run_limited("analyze '" + name + "' --json -");
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << r.out.substr(0, 300);
  EXPECT_NE(j["input"]["path"].get<std::string>().find("caf"), std::string::npos);

  const CliRun missing = run_limited("analyze '" + (dir_ / "gon\xe9\n.ply").string() + "'");
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(count_lines(missing.err), 1) << missing.err;
  EXPECT_NE(missing.err.find("gon\\xe9\\x0a.ply"), std::string::npos) << missing.err;
  EXPECT_EQ(missing.err.find('\x1b'), std::string::npos);

  const CliRun report = run_limited("analyze '" + name + "'");
  ASSERT_EQ(report.status, 0) << report.err;
  EXPECT_NE(report.out.find("caf\\xe9\\x1b[31m.ply"), std::string::npos) << report.out;
}

// Item 12: one line for every error, usage errors included; reports go to
// stdout, never before the error.
TEST_F(BadInput, EveryErrorIsExactlyOneLine) {
  expect_refused(run_limited("frobnicate"), "unknown command frobnicate");
  expect_refused(run_limited(""), "a command is required");
  expect_refused(run_limited("analyze"), "analyze: FILE is required");
  expect_refused(run_limited("analyze " + cloud() + " --bogus"), "--bogus");
  expect_refused(run_limited("stereo a.png"), "stereo:");
  expect_refused(run_limited("replay --db x.db"), "--mission");
  // An error after the analysis (the overlay cannot be written): no report.
  expect_refused(run_limited("analyze " + cloud() + " --overlay /dev/null"), "/dev/null");
  // Success: the report on stdout, nothing on stderr.
  const CliRun ok = run_limited("analyze " + cloud());
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(ok.err.empty()) << ok.err;
  EXPECT_NE(ok.out.find("acceptable cells"), std::string::npos) << ok.out;
  // Help is not an error.
  const CliRun help = run_limited("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("analyze"), std::string::npos);
  EXPECT_TRUE(help.err.empty());
}

}  // namespace
}  // namespace nadir
