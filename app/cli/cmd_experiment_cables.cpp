// nadir-cli experiment-cables: the thesis' cable experiment (Tables 3.1, 3.2)
// in the simulator, as a table beside the thesis' results and as a plot.
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <unistd.h>

#include "app/cli/analysis_io.h"
#include "app/cli/command_registry.h"
#include "engine/experiments/cable_experiment.h"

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

void print_row(const CableCaseResult& r, const CableOutcome& c) {
  std::printf("%-11s %5.0f %6.2f   %-6s    %s     %s (%5.1f)   %-3s    %s\n", r.spec.id.c_str(),
              c.truth.orientation_deg, c.truth.distance_m, mark(thesis_found(r.spec.id, c.truth)),
              mark(c.found_view1), mark(c.found_view2), c.expected_view2_deg,
              c.hidden_warning ? "yes" : "no",
              c.found_view1 || c.found_view2 ? "seen" : "MISSED BY BOTH VIEWS");
}

// Orientation on x, one row of dots per view and height; green found, red missed.
cv::Mat plot(const std::vector<CableCaseResult>& results) {
  const int w = 760, h = 300, left = 120, right = 20;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const char* rows[] = {"view 1, 1.09 m", "view 2, 1.09 m", "view 1, 0.74 m", "view 2, 0.74 m"};
  auto x_of = [&](double deg) { return left + int((w - left - right) * deg / 180.0); };
  for (int r = 0; r < 4; ++r) {
    const int y = 50 + r * 55;
    cv::line(img, {left, y}, {w - right, y}, cv::Scalar(220, 220, 220), 1);
    cv::putText(img, rows[r], {5, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
  }
  for (int deg = 0; deg <= 180; deg += 30) {
    cv::line(img, {x_of(deg), 270}, {x_of(deg), 276}, cv::Scalar(0, 0, 0), 1);
    cv::putText(img, std::to_string(deg), {x_of(deg) - 10, 292}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::putText(img, "cable orientation in view 1 (deg from the stereo baseline)", {left, 18},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  for (const CableCaseResult& r : results) {
    if (r.spec.cables.size() != 1) continue;
    const CableOutcome& c = r.cables[0];
    const int base = c.truth.distance_m > 1.0 ? 0 : 2;
    for (int v = 0; v < 2; ++v) {
      const bool found = v == 0 ? c.found_view1 : c.found_view2;
      const cv::Point p(x_of(c.truth.orientation_deg), 50 + (base + v) * 55);
      cv::circle(img, p, 7, found ? cv::Scalar(60, 170, 60) : cv::Scalar(40, 40, 220), cv::FILLED,
                 cv::LINE_AA);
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
  std::printf("Cable experiment (thesis Tables 3.1, 3.2): ground %.2f m below the camera, "
              "second view after a %.0f deg yaw\n\n",
              options.ground_distance_m, options.yaw_change_deg);
  std::printf("%-11s %5s %6s   %-9s %-8s  %-16s  %-6s %s\n", "case", "deg", "dist_m", "thesis",
              "view 1", "view 2 (deg)", "warned", "two-view plan");
  std::vector<CableCaseResult> results;
  int missed_single = 0, missed_two = 0, false_cables = 0;
  for (const CableCase& c : thesis_cable_cases()) {
    if (isatty(STDERR_FILENO)) std::fprintf(stderr, "  running %s...\r", c.id.c_str());
    results.push_back(run_cable_case(c, options));
    for (const CableOutcome& out : results.back().cables) {
      print_row(results.back(), out);
      missed_single += !out.found_view1;
      missed_two += !out.found_view1 && !out.found_view2;
    }
    false_cables += results.back().false_cables_view1 + results.back().false_cables_view2;
  }
  std::printf("\nview 1 alone missed %d cable(s) (the thesis: 3); the two-view plan missed %d "
              "(the thesis: 0); %d false cable(s) reported\n",
              missed_single, missed_two, false_cables);
  std::fflush(stdout);
  if (!o.plot_out.empty())
    if (Status s = write_png(o.plot_out, plot(results)); !s) return fail_bad_input(s.error().message);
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
          ->capture_default_str();
      sub.add_option("--seed", o->seed, "terrain seed")->capture_default_str();
      sub.add_option("--plot", o->plot_out, "write a plot of orientation vs detection (PNG)");
      sub.add_option("--json", o->json_out, "write the results as JSON to a file, or - for stdout");
      return [o] { return run_experiment(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
