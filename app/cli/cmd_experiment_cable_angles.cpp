// nadir-cli experiment-cable-angles: the cable detector's response curve by
// angle from the stereo baseline and height above the ground (issue 11), on
// tuning and held-out seeds, and the false cables on ground-only scenes.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/analysis_io.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "engine/analysis/analysis_params.h"
#include "engine/experiments/cable_angle_experiment.h"

namespace nadir::cli {
namespace {

struct Options {
  std::string angles = "0,2.5,5,7.5,10,12.5,15,17.5,20,22.5,25,30,40,50,60,75,90";
  std::string heights = "0.3,0.6,0.9,1.2";
  std::string seeds = "1-4";
  std::string held_out = "101-104";
  std::string ground_scenes = "flat_no_cables,ground_cable,pallet_site";
  std::string ground_seeds = "1-8,101-108";
  std::vector<std::string> set;  // cables.KEY=VALUE
  std::string json_out;
  double altitude_m = 2.5;
  bool no_truth = false, runs = false;
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ','))
    if (!part.empty()) out.push_back(part);
  return out;
}

Expected<std::vector<double>> numbers(const std::string& text, const std::string& flag) {
  std::vector<double> out;
  for (const std::string& s : split(text)) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end || !std::isfinite(v))
      return Error{flag + ": '" + s + "' is not a number"};
    out.push_back(v);
  }
  if (out.empty()) return Error{flag + ": empty list"};
  return out;
}

// "1-4,101" -> 1 2 3 4 101.
Expected<std::vector<std::uint32_t>> seed_list(const std::string& text, const std::string& flag) {
  std::vector<std::uint32_t> out;
  for (const std::string& s : split(text)) {
    unsigned long a = 0, b = 0;
    char dash = 0, extra = 0;
    const int n = std::sscanf(s.c_str(), "%lu%c%lu%c", &a, &dash, &b, &extra);
    if (n == 1)
      b = a;
    else if (n != 3 || dash != '-' || b < a || b - a > 10000)
      return Error{flag + ": '" + s + "' is not a seed or a range a-b"};
    for (unsigned long k = a; k <= b; ++k) out.push_back(std::uint32_t(k));
  }
  return out;
}

// The detector's parameters with cables.KEY=VALUE overrides (JSON values),
// checked as a params file would be.
Expected<CableParams> cable_params(const std::vector<std::string>& set) {
  nlohmann::json j = analysis_params_to_json(AnalysisParams{});
  for (const std::string& kv : set) {
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos) return Error{"--set: '" + kv + "': expected KEY=VALUE"};
    const nlohmann::json v = nlohmann::json::parse(kv.substr(eq + 1), nullptr, false);
    if (v.is_discarded()) return Error{"--set: '" + kv + "': the value is not JSON"};
    j["cables"][kv.substr(0, eq)] = v;
  }
  Expected<AnalysisParams> p = analysis_params_from_json(j, "--set");
  if (!p) return p.error();
  return p->cables;
}

struct Cell {
  int runs = 0, found = 0, false_cables = 0;
};

void print_curve(std::FILE* out, const std::vector<CableAngleRun>& runs,
                 const std::vector<double>& heights, const char* title) {
  std::map<double, std::map<double, Cell>> cells;
  std::map<double, std::map<CableMissReason, int>> reasons;
  std::map<double, std::pair<double, int>> recall;  // sum, count
  std::map<double, std::pair<double, int>> votes;
  for (const CableAngleRun& r : runs) {
    Cell& c = cells[r.angle_deg][r.height_m];
    ++c.runs;
    c.found += r.found;
    c.false_cables += r.false_cables;
    ++reasons[r.angle_deg][r.reason];
    if (std::isfinite(r.stereo_cable_recall)) {
      recall[r.angle_deg].first += r.stereo_cable_recall;
      ++recall[r.angle_deg].second;
    }
    votes[r.angle_deg].first += r.best_votes_near;
    ++votes[r.angle_deg].second;
  }
  std::fprintf(out, "%s\n%7s", title, "deg");
  for (double h : heights) std::fprintf(out, "  %5.2f m", h);
  std::fprintf(out,
               "   false  recall  votes  misses: no_votes/not_ridge/below_ratio/not_examined\n");
  int total = 0, found = 0, falses = 0;
  for (auto& [angle, by_height] : cells) {
    std::fprintf(out, "%7.1f", angle);
    int f = 0;
    for (double h : heights) {
      const Cell& c = by_height[h];
      std::fprintf(out, "  %3d/%-3d", c.found, c.runs);
      f += c.false_cables;
      total += c.runs;
      found += c.found;
    }
    falses += f;
    const auto& rc = recall[angle];
    const auto& vt = votes[angle];
    auto& rs = reasons[angle];
    std::fprintf(out, "   %5d  %5.0f%%  %5.0f  %d/%d/%d/%d\n", f,
                 rc.second ? 100 * rc.first / rc.second : NAN,
                 vt.second ? vt.first / vt.second : 0.0, rs[CableMissReason::NoVotes],
                 rs[CableMissReason::NotRidge], rs[CableMissReason::BelowRatio],
                 rs[CableMissReason::NotExamined]);
  }
  std::fprintf(out, "found %d of %d, %d false cable(s)\n\n", found, total, falses);
}

nlohmann::json runs_json(const std::vector<CableAngleRun>& runs) {
  nlohmann::json a = nlohmann::json::array();
  for (const CableAngleRun& r : runs)
    a.push_back({{"angle_deg", r.angle_deg},
                 {"orientation_deg", r.orientation_deg},
                 {"height_m", r.height_m},
                 {"seed", r.seed},
                 {"found", r.found},
                 {"false_cables", r.false_cables},
                 {"detected", r.detected},
                 {"stereo_cable_recall", std::isfinite(r.stereo_cable_recall)
                                             ? nlohmann::json(r.stereo_cable_recall)
                                             : nlohmann::json()},
                 {"edge_pixels", r.edge_pixels},
                 {"best_votes_near", r.best_votes_near},
                 {"pair_fraction", r.pair_fraction},
                 {"reason", miss_reason_name(r.reason)}});
  return a;
}

int run(const Options& o) {
  auto angles = numbers(o.angles, "--angles");
  auto heights = numbers(o.heights, "--heights");
  auto seeds = seed_list(o.seeds, "--seeds");
  auto held = seed_list(o.held_out, "--held-out");
  auto ground_seeds = seed_list(o.ground_seeds, "--ground-seeds");
  auto params = cable_params(o.set);
  if (!angles) return fail_bad_input(angles.error().message);
  if (!heights) return fail_bad_input(heights.error().message);
  if (!seeds) return fail_bad_input(seeds.error().message);
  if (!held) return fail_bad_input(held.error().message);
  if (!ground_seeds) return fail_bad_input(ground_seeds.error().message);
  if (!params) return fail_bad_input(params.error().message);
  for (double a : *angles)
    if (a < 0 || a > 90) return fail_bad_input("--angles: each in [0, 90] deg");
  for (double h : *heights)
    if (h <= 0 || h >= o.altitude_m - 0.8)
      return fail_bad_input("--heights: each above 0 and nearer than the matcher's 0.8 m");
  if (Status s = check_output_paths({o.json_out}); !s) return fail_bad_input(s.error().message);

  std::FILE* out = o.json_out == "-" ? std::fopen("/dev/null", "w") : stdout;
  if (!out) out = stdout;
  const bool tty = isatty(STDERR_FILENO);
  auto progress = [tty](int k, int n) {
    if (tty) std::fprintf(stderr, "  %d/%d\r", k, n);
  };
  CableAngleOptions opt;
  opt.angles_deg = *angles;
  opt.heights_m = *heights;
  opt.altitude_m = o.altitude_m;
  opt.stereo_truth = !o.no_truth;
  opt.params = *params;
  std::fprintf(out,
               "Cable response curve: one elevated cable, ground %.2f m below the default rig, "
               "found = a cable within %.0f deg; by angle from the baseline (deg) and height "
               "above the ground (m)\n"
               "recall: the cable's pixels the matcher gave a point at cable depth; votes: "
               "mean of the strongest peak within 5 deg of the cable\n\n",
               o.altitude_m, opt.match_tolerance_deg);
  nlohmann::json j;
  for (int part = 0; part < 2; ++part) {
    opt.seeds = part == 0 ? *seeds : *held;
    if (opt.seeds.empty()) continue;
    const CableAngleResult r = run_cable_angle_experiment(opt, progress);
    const std::string title = std::string(part == 0 ? "tuning seeds " : "held-out seeds ") +
                              (part == 0 ? o.seeds : o.held_out);
    print_curve(out, r.runs, *heights, title.c_str());
    if (o.runs)
      for (const CableAngleRun& run : r.runs)
        std::fprintf(out,
                     "  %5.1f deg (%5.1f) %.2f m seed %u: %s, %d false, recall %.2f, "
                     "%d edges, votes %d, pair %.2f\n",
                     run.angle_deg, run.orientation_deg, run.height_m, run.seed,
                     miss_reason_name(run.reason), run.false_cables, run.stereo_cable_recall,
                     run.edge_pixels, run.best_votes_near, run.pair_fraction);
    j[part == 0 ? "tuning" : "held_out"] = runs_json(r.runs);
  }
  const std::vector<std::string> scenes = split(o.ground_scenes);
  if (!scenes.empty() && !ground_seeds->empty()) {
    const std::vector<GroundOnlyRun> g =
        run_ground_only_scenes(scenes, *ground_seeds, *params, progress);
    std::map<std::string, std::pair<int, int>> per_scene;  // captures, false cables
    nlohmann::json ga = nlohmann::json::array();
    int failed = 0, strongest = 0;
    for (const GroundOnlyRun& r : g) {
      if (!r.ok) {
        ++failed;
        continue;
      }
      ++per_scene[r.scene].first;
      per_scene[r.scene].second += r.cables;
      strongest = std::max(strongest, r.best_candidate_votes);
      ga.push_back({{"scene", r.scene},
                    {"seed", r.seed},
                    {"yaw_deg", r.yaw_deg},
                    {"cables", r.cables},
                    {"best_candidate_votes", r.best_candidate_votes}});
    }
    std::fprintf(out, "ground-only scenes (seeds %s, yaw 0 and 45):", o.ground_seeds.c_str());
    for (const auto& [name, c] : per_scene)
      std::fprintf(out, " %s %d false in %d captures;", name.c_str(), c.second, c.first);
    std::fprintf(out, " strongest examined peak %d votes\n", strongest);
    j["ground_only"] = ga;
    if (failed) return fail_internal(std::to_string(failed) + " ground-only capture(s) failed");
  }
  if (out != stdout) std::fclose(out);
  if (!o.json_out.empty())
    if (Status s = write_json(o.json_out, j); !s) return fail_bad_input(s.error().message);
  return kExitOk;
}

const RegisterCommand kExperimentCableAngles{
    "experiment-cable-angles",
    "The cable detector's response curve by angle from the baseline and height, and ground-only "
    "scenes",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<Options>();
      sub.add_option("--angles", o->angles, "angles from the baseline, deg (comma list)")
          ->capture_default_str();
      sub.add_option("--heights", o->heights, "cable heights above the ground, m (comma list)")
          ->capture_default_str();
      sub.add_option("--seeds", o->seeds, "tuning seeds (1-4,7)")->capture_default_str();
      sub.add_option("--held-out", o->held_out, "held-out seeds; empty for none")
          ->capture_default_str();
      sub.add_option("--ground-scenes", o->ground_scenes, "ground-only scenes; empty for none")
          ->capture_default_str();
      sub.add_option("--ground-seeds", o->ground_seeds, "their seeds")->capture_default_str();
      sub.add_option("--set", o->set, "detector override cables.KEY=JSON (repeatable)");
      sub.add_option("--altitude-m", o->altitude_m, "camera height above the ground")
          ->capture_default_str()
          ->check(finite_in(1.5, 20));
      sub.add_flag("--no-truth", o->no_truth, "skip the stereo recall (faster)");
      sub.add_flag("--runs", o->runs, "print every run");
      sub.add_option("--json", o->json_out, "write every run as JSON to a file, or - for stdout");
      return [o] { return run(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
