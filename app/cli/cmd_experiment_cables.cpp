// nadir-cli experiment-cables: the thesis' cable experiment (Tables 3.1, 3.2)
// in the simulator, as a table beside the thesis' results and as a plot.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "app/cli/analysis_io.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "engine/experiments/cable_experiment.h"
#include "engine/image/image_io.h"

namespace nadir::cli {
namespace {

struct ExperimentOptions {
  std::string json_out, plot_out;
  double ground_distance_m = 1.9;
  std::uint32_t seed = 1;
};

// The thesis found every cable in its single view except those nearly
// parallel to the baseline: 0_H1, 0_H2 and the 179 deg cable of Cross_45_1.
bool thesis_found(const std::string& id, const ExperimentCable& c) {
  if (id == "0_H1" || id == "0_H2") return false;
  return !(id == "Cross_45_1" && c.orientation_deg == 179);
}

const char* mark(bool found) { return found ? "found " : "MISSED"; }

void print_row(std::FILE* out, const CableCaseResult& r, const CableOutcome& c) {
  std::fprintf(out, "%-11s %5.0f %6.2f   %-6s    %s     %s (%5.1f)   %-3s    %s\n",
               r.spec.id.c_str(), c.truth.orientation_deg, c.truth.distance_m,
               mark(thesis_found(r.spec.id, c.truth)), mark(c.found_view1), mark(c.found_view2),
               c.expected_view2_deg, c.hidden_warning ? "yes" : "no",
               c.found_view1 || c.found_view2 ? "seen" : "MISSED BY BOTH VIEWS");
}

// Orientation in view 1 on x; one row per view and cable distance, then the
// crossings. Green: detected, red: missed; a black ring marks the cables the
// thesis missed in its single view; squares are the crossings' 0.74 m cables.
cv::Mat plot(const std::vector<CableCaseResult>& results) {
  const int w = 980, h = 520, left = 250, right = 30, top = 70, row_h = 56;
  const cv::Scalar black(0, 0, 0), grey(215, 215, 215), green(60, 170, 60), red(40, 40, 220);
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  auto text = [&](const std::string& s, cv::Point at, double scale, int thick = 1) {
    cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, black, thick, cv::LINE_AA);
  };
  const char* rows[] = {"1.09 m, view 1",    "1.09 m, view 2 (yaw 45)",
                        "0.74 m, view 1",    "0.74 m, view 2 (yaw 45)",
                        "crossings, view 1", "crossings, view 2 (yaw 45)"};
  auto x_of = [&](double deg) { return left + int((w - left - right) * deg / 180.0); };
  auto y_of = [&](int row) { return top + 20 + row * row_h; };
  const int axis_y = y_of(5) + 35;
  text("Thesis cable experiment (Tables 3.1, 3.2) in the simulator: detected per view", {20, 30},
       0.65, 2);
  for (int deg = 0; deg <= 180; deg += 30) {
    cv::line(img, {x_of(deg), top}, {x_of(deg), axis_y}, grey, 1);
    cv::line(img, {x_of(deg), axis_y}, {x_of(deg), axis_y + 7}, black, 1);
    text(std::to_string(deg), {x_of(deg) - 12, axis_y + 26}, 0.55);
  }
  cv::line(img, {left, axis_y}, {w - right, axis_y}, black, 1);
  text("cable orientation in view 1 (deg; 0 and 180 = parallel to the stereo baseline)",
       {left - 60, axis_y + 55}, 0.55);
  for (int r = 0; r < 6; ++r) {
    cv::line(img, {left, y_of(r)}, {w - right, y_of(r)}, grey, 1);
    text(rows[r], {12, y_of(r) + 6}, 0.55);
  }
  // Legend.
  const int ly = h - 22;
  cv::circle(img, {30, ly - 5}, 8, green, cv::FILLED, cv::LINE_AA);
  text("detected", {44, ly}, 0.5);
  cv::circle(img, {150, ly - 5}, 8, red, cv::FILLED, cv::LINE_AA);
  text("missed", {164, ly}, 0.5);
  cv::circle(img, {262, ly - 5}, 12, black, 2, cv::LINE_AA);
  text("missed by the thesis (one view)", {280, ly}, 0.5);
  cv::rectangle(img, {560, ly - 13}, {576, ly + 3}, cv::Scalar(120, 120, 120), cv::FILLED);
  text("crossing: 0.74 m cable (low), 1.09 m (high)", {584, ly}, 0.5);

  for (const CableCaseResult& r : results) {
    const bool crossing = r.spec.cables.size() > 1;
    for (const CableOutcome& c : r.cables) {
      const bool near = c.truth.distance_m < 1.0;
      const int base = crossing ? 4 : (near ? 2 : 0);
      for (int v = 0; v < 2; ++v) {
        const bool found = v == 0 ? c.found_view1 : c.found_view2;
        // A crossing's two cables sit just above (1.09 m) and below (0.74 m)
        // the row line, so close orientations (45/46, 86/85) stay apart.
        const int dy = crossing ? (near ? 10 : -10) : 0;
        const cv::Point p(x_of(c.truth.orientation_deg), y_of(base + v) + dy);
        const cv::Scalar colour = found ? green : red;
        if (crossing && near)
          cv::rectangle(img, p - cv::Point(7, 7), p + cv::Point(7, 7), colour, cv::FILLED);
        else
          cv::circle(img, p, crossing ? 7 : 8, colour, cv::FILLED, cv::LINE_AA);
        if (v == 0 && !thesis_found(r.spec.id, c.truth))
          cv::circle(img, p, crossing ? 11 : 12, black, 2, cv::LINE_AA);
      }
    }
  }
  return img;
}

nlohmann::json to_json(const std::vector<CableCaseResult>& results) {
  nlohmann::json cases = nlohmann::json::array();
  for (const CableCaseResult& r : results) {
    nlohmann::json cables = nlohmann::json::array();
    for (const CableOutcome& c : r.cables)
      cables.push_back({{"orientation_deg", c.truth.orientation_deg},
                        {"distance_m", c.truth.distance_m},
                        {"thesis_found", thesis_found(r.spec.id, c.truth)},
                        {"found_view1", c.found_view1},
                        {"found_view2", c.found_view2},
                        {"expected_view2_deg", c.expected_view2_deg},
                        {"hidden_warning", c.hidden_warning}});
    cases.push_back({{"id", r.spec.id},
                     {"cables", cables},
                     {"false_cables", {r.false_cables_view1, r.false_cables_view2}},
                     {"density_view1", r.stereo_density_view1}});
  }
  return {{"cases", cases}};
}

int run_experiment(const ExperimentOptions& o) {
  CableExperimentOptions options;
  options.ground_distance_m = o.ground_distance_m;
  options.seed = o.seed;
  // The cases take a while: refuse an output nobody can write before, not after.
  if (Status s = check_output_paths({o.plot_out, o.json_out}); !s)
    return fail_bad_input(s.error().message);
  for (const std::string* path : {&o.plot_out, &o.json_out}) {
    if (path->empty() || *path == "-") continue;
    const std::filesystem::path parent = std::filesystem::path(*path).parent_path();
    std::error_code ec;
    if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
      return fail_bad_input(*path + ": no such directory " + parent.string());
  }
  // With --json - the JSON owns stdout and the table is not printed; stderr
  // carries only an error.
  std::FILE* out = o.json_out == "-" ? std::fopen("/dev/null", "w") : stdout;
  if (!out) out = stdout;
  std::fprintf(out,
               "Cable experiment (thesis Tables 3.1, 3.2): ground %.2f m below the camera, "
               "second view after a %.0f deg yaw\n\n",
               options.ground_distance_m, options.yaw_change_deg);
  std::fprintf(out, "%-11s %5s %6s   %-9s %-8s  %-16s  %-6s %s\n", "case", "deg", "dist_m",
               "thesis", "view 1", "view 2 (deg)", "warned", "two-view plan");
  std::vector<CableCaseResult> results;
  int missed_single = 0, missed_two = 0, false_cables = 0;
  for (const CableCase& c : thesis_cable_cases()) {
    if (isatty(STDERR_FILENO)) std::fprintf(stderr, "  running %s...\r", c.id.c_str());
    results.push_back(run_cable_case(c, options));
    for (const CableOutcome& cable : results.back().cables) {
      print_row(out, results.back(), cable);
      missed_single += !cable.found_view1;
      missed_two += !cable.found_view1 && !cable.found_view2;
    }
    false_cables += results.back().false_cables_view1 + results.back().false_cables_view2;
  }
  std::fprintf(out,
               "\nview 1 alone missed %d cable(s) (the thesis: 3); the two-view plan missed %d "
               "(the thesis: 0); %d false cable(s) reported\n",
               missed_single, missed_two, false_cables);
  if (out != stdout) std::fclose(out);
  if (!o.plot_out.empty())
    if (Status s = write_png(o.plot_out, plot(results)); !s)
      return fail_bad_input(s.error().message);
  if (!o.json_out.empty())
    if (Status s = write_json(o.json_out, to_json(results)); !s)
      return fail_bad_input(s.error().message);
  return kExitOk;
}

const RegisterCommand kExperimentCables{
    "experiment-cables",
    "Reproduce the thesis' cable experiment (Tables 3.1 and 3.2) in the simulator",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<ExperimentOptions>();
      sub.add_option("--ground-distance-m", o->ground_distance_m, "camera height above the ground")
          ->capture_default_str()
          ->check(finite_in(1.2, 20));
      sub.add_option("--seed", o->seed, "terrain seed")
          ->capture_default_str()
          ->check(unsigned_up_to(UINT32_MAX));
      sub.add_option("--plot", o->plot_out, "write a plot of orientation vs detection (PNG)");
      sub.add_option("--json", o->json_out, "write the results as JSON to a file, or - for stdout");
      return [o] { return run_experiment(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
