// nadir-cli experiment-sites (issue 10, item 5): is the site a headless
// mission chooses truly safe for the robot? Each seed's mission is flown by
// the scripted operator to touch-down (or its refusal), and the chosen site
// is judged by the simulator's truth (engine/experiments/site_truth.h): the
// footprint's true slope and step, the true horizontal cable distance beside
// the tool's, the touch-down tilt; refusals are checked against the truly
// safe sites in view, and every cell of both views against the true terrain
// (cell_confusion.h). It measures only: nothing here tunes the mission
// (--params runs it with other analysis parameters, to draw the curves the
// defaults are chosen from).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/analysis_io.h"
#include "app/cli/cell_confusion.h"
#include "app/cli/command_registry.h"
#include "app/cli/mission_summary.h"
#include "engine/experiments/site_truth.h"
#include "mission/auto_operator.h"
#include "mission/cross_view_site.h"
#include "mission/fused_capture.h"
#include "mission/memory_store.h"
#include "mission/robot_cell.h"
#include "mission/sim/sim_devices.h"
#include "mission/sim/sim_mission_info.h"

namespace nadir::cli {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kCandidateStepM = 0.05;  // spacing of the candidate centres in view
constexpr double kTiltLimitDeg = 10;      // a touch-down tilted more is counted

struct SitesExperimentOptions {
  std::string scene = "mission_default";
  std::string seeds = "1-40";
  std::string json_out;
  std::string params_file;   // analysis parameters (JSON); empty: the defaults
  bool list_unsafe = false;  // print every clearly unsafe cell accepted
  int resurveys = 0;         // the scripted operator's re-surveys when no site passes
};

struct SeedRange {
  std::uint64_t first = 0, last = 0;
};

// "N" or "A-B" with A <= B.
Expected<SeedRange> parse_seed_range(const std::string& text) {
  const Error bad{"--seeds '" + text + "': expected a seed N or a range A-B with A <= B"};
  const char* end = text.data() + text.size();
  SeedRange r;
  auto [p, ec] = std::from_chars(text.data(), end, r.first);
  if (ec != std::errc() || p == text.data()) return bad;
  r.last = r.first;
  if (p != end) {
    if (*p != '-') return bad;
    auto [q, ec2] = std::from_chars(p + 1, end, r.last);
    if (ec2 != std::errc() || q == p + 1 || q != end) return bad;
  }
  if (r.last < r.first || r.last > UINT32_MAX || r.last - r.first >= 10000) return bad;
  return r;
}

// Per-cell verdicts of view 2's grid against the true terrain.
struct CellConfusion {
  int acceptable_traversable = 0, acceptable_not = 0;
  int unacceptable_traversable = 0, unacceptable_not = 0;
  void add(const CellConfusion& o) {
    acceptable_traversable += o.acceptable_traversable, acceptable_not += o.acceptable_not;
    unacceptable_traversable += o.unacceptable_traversable, unacceptable_not += o.unacceptable_not;
  }
};

// Candidate centres every kCandidateStepM whose whole disc lies in view 2's
// ground footprint, and how many of them are truly safe (-1: unknown).
struct SafeCentres {
  int in_view = -1, safe_in_view = -1;
  int analysed = -1, safe_analysed = -1;
  // For a refusal: truly safe centres in view with the disc the tool keeps
  // (footprint, margin and sway), so that a refusal the margin explains is
  // told from one it does not.
  double tool_disc_m = kNaN;
  int safe_in_view_tool_disc = -1;
};

struct SiteRow {
  std::uint64_t seed = 0;
  std::string outcome;
  bool chosen = false;
  int row = -1, col = -1;
  bool recommended = false;
  double x_m = kNaN, y_m = kNaN;
  SiteTruth truth{kNaN, kNaN, kNaN, false};
  double tool_cable_m = kNaN;  // nearest_cable_m; infinity: no cable seen
  int resurveys = 0;           // the scripted operator's, before a site passed or it gave up
  bool touched_down = false;
  Eigen::Vector3d touchdown_m = Eigen::Vector3d::Constant(kNaN);
  double tilt_deg = kNaN;
  // Horizontal, from the chosen site's centre: the touch-down scatter.
  double touchdown_offset_m = kNaN;
  // What the tool allows for it: hover height above the site x tan(sway_deg).
  double scatter_allowance_m = kNaN;
  // The truth rule at the touch-down point instead of the site centre.
  SiteTruth touchdown_truth{kNaN, kNaN, kNaN, false};
  bool under_cable = false;
  SafeCentres centres;
  CellConfusion cells;
  CellConfusionTotals flat_cells;  // both views, against each cell's whole footprint
  CellConfusionTotals map_cells;   // the fused map's, where either view saw
  double error_m() const { return tool_cable_m - truth.cable_distance_m; }
  bool refused() const { return outcome == "no_safe_site"; }
};

// The mission's outcome as experiment-sites names it.
std::string outcome_of(const MissionModel& m) {
  if (m.state == MissionState::Track) return "completed";
  if (!is_terminal(m.state)) return "timeout";
  return summary_outcome(m);  // as mission --json
}

double median_z_m(const PointCloud& cloud) {
  std::vector<float> z;
  z.reserve(cloud.points.size());
  for (const CloudPoint& p : cloud.points) z.push_back(p.z_m);
  if (z.empty()) return kNaN;
  std::nth_element(z.begin(), z.begin() + long(z.size() / 2), z.end());
  return z[z.size() / 2];
}

// Counts the candidate centres of the camera-frame ground rectangle
// [x0, x1] x [y0, y1] (shrunk by the disc) and the truly safe ones.
void count_centres(const sim::World& world, const SiteTruthRule& rule, const CaptureOutcome& c,
                   const double box_m[4], int* total, int* safe) {
  const CaptureGroundFrame f = capture_ground_frame(c);
  const double r = rule.disc_radius_m;
  *total = *safe = 0;
  for (double y = box_m[2] + r; y <= box_m[3] - r + 1e-9; y += kCandidateStepM)
    for (double x = box_m[0] + r; x <= box_m[1] - r + 1e-9; x += kCandidateStepM) {
      const double e = f.cam_e + x * f.right_e - y * f.fwd_e;
      const double n = f.cam_n + x * f.right_n - y * f.fwd_n;
      ++*total;
      *safe += site_truth(world, e, n, rule).safe;
    }
}

// View 2's image corners on the ground (pinhole at the cloud's median depth),
// the whole image and the columns from the first analysed one on.
SafeCentres safe_centres(const sim::World& world, const SiteTruthRule& rule,
                         const CaptureOutcome& c) {
  SafeCentres out;
  const PlaneGrid& g = c.analysis.grid;
  const double z = median_z_m(c.capture.cloud);
  if (!g.has_camera || !std::isfinite(z)) return out;
  int col0 = g.width_px;
  for (const CellPlane& cell : g.cells)
    if (cell.valid) col0 = std::min(col0, cell.col0);
  const auto x_at = [&](double col) { return (col - g.cx_px) / g.fx_px * z; };
  const auto y_at = [&](double row) { return (row - g.cy_px) / g.fy_px * z; };
  const double view[4] = {x_at(-0.5), x_at(g.width_px - 0.5), y_at(-0.5), y_at(g.height_px - 0.5)};
  count_centres(world, rule, c, view, &out.in_view, &out.safe_in_view);
  const double part[4] = {x_at(col0 - 0.5), view[1], view[2], view[3]};
  count_centres(world, rule, c, part, &out.analysed, &out.safe_analysed);
  return out;
}

// Each valid cell of view 2: acceptable to the tool, and truly traversable
// (its inscribed disc's true slope and step within the rule; cables ignored).
CellConfusion cell_confusion(const sim::World& world, const SiteTruthRule& rule,
                             const CaptureOutcome& c) {
  CellConfusion out;
  const std::vector<CellPlane>& cells = c.analysis.grid.cells;
  const std::vector<bool>& acceptable = c.analysis.traversability.acceptable;
  for (std::size_t i = 0; i < cells.size() && i < acceptable.size(); ++i) {
    if (!cells[i].valid) continue;
    SiteTruthRule cell_rule = rule;
    cell_rule.disc_radius_m = 0.5 * std::sqrt(std::max(cells[i].area_m2, 0.0));
    const WorldPoint p = cell_world_position(c, cells[i].row, cells[i].col);
    const bool truly = terrain_truth(world, p.east_m, p.north_m, cell_rule).safe;
    if (acceptable[i])
      (truly ? out.acceptable_traversable : out.acceptable_not) += 1;
    else
      (truly ? out.unacceptable_traversable : out.unacceptable_not) += 1;
  }
  return out;
}

// The chosen site, its truth and the tool's cable distance there.
void judge_site(const MissionModel& m, const sim::World& world, const SiteTruthRule& rule,
                SiteRow* r) {
  const CaptureOutcome* c = m.site_capture();
  r->chosen = m.site.row >= 0 && c != nullptr;
  if (!r->chosen) return;
  r->row = m.site.row, r->col = m.site.col, r->recommended = m.site.recommended;
  const WorldPoint p = cell_world_position(*c, r->row, r->col);
  r->x_m = p.east_m, r->y_m = p.north_m;  // world x east, y north
  r->truth = site_truth(world, r->x_m, r->y_m, rule);
  r->under_cable = r->truth.cable_distance_m < rule.disc_radius_m;
  if (m.capture(1) && m.capture(2) && m.cable_views)
    r->tool_cable_m = nearest_cable_m(m, r->row, r->col);
}

// Where the robot touched down against the chosen site: its horizontal offset
// from the centre, the tool's allowance for it there, and the truth at it.
void judge_touchdown(const sim::World& world, const SiteTruthRule& rule, const SiteParams& site,
                     const Eigen::Vector3d& at_m, double tilt_deg, SiteRow* r) {
  r->touched_down = true;
  r->touchdown_m = at_m;
  r->tilt_deg = tilt_deg;
  r->touchdown_truth = site_truth(world, at_m.x(), at_m.y(), rule);
  if (!r->chosen) return;
  r->touchdown_offset_m = std::hypot(at_m.x() - r->x_m, at_m.y() - r->y_m);
  const double height_m = world.uav.spec().altitude_m - world.terrain->height_m(r->x_m, r->y_m);
  r->scatter_allowance_m = std::max(0.0, height_m) * std::tan(site.sway_deg * M_PI / 180);
}

// Flies one seed's mission to touch-down, a refusal or 600 s.
Expected<SiteRow> run_seed(const SitesExperimentOptions& o, const AnalysisParams& params,
                           std::uint64_t seed) {
  Expected<sim::World> world = build_sim_world({o.scene, seed, false});  // the truth
  if (!world) return world.error();
  auto sim = SimDevices::create({o.scene, seed, false});
  if (!sim) return sim.error();
  MemoryMissionStore store;
  ManualClock clock;
  MissionConfig config;
  config.control_period_s = 0.2;
  config.analysis = params;
  Mission mission((*sim)->devices(), store, clock, config, /*synchronous_work=*/true);
  if (Status s = mission.open(sim_mission_info("experiment", o.scene, seed, config, **sim)); !s)
    return s.error();
  const MissionModel& m = mission.model();
  AutoOperatorScript script;
  script.max_resurveys = o.resurveys;
  AutoOperator op(mission, nullptr, script);
  while (m.state != MissionState::Track && !is_terminal(m.state) && m.t_s <= 600) {
    op.act();
    clock.advance(0.1);
    mission.update();
  }
  const SiteTruthRule rule = site_truth_rule_for_robot(*world);
  SiteRow r;
  r.seed = seed;
  r.outcome = outcome_of(m);
  r.resurveys = m.resurveys;
  judge_site(m, *world, rule, &r);
  if (m.state == MissionState::Track)
    if (const auto touchdown = (*sim)->touchdown_truth())
      judge_touchdown(*world, rule, params.site, touchdown->base_center_m, touchdown->tilt_deg, &r);
  if (const CaptureOutcome* c2 = m.capture(2)) {
    r.centres = safe_centres(*world, rule, *c2);
    r.cells = cell_confusion(*world, rule, *c2);
    if (r.refused()) {
      SiteTruthRule tool_disc = rule;
      tool_disc.disc_radius_m = params.site.footprint_radius_m(median_z_m(c2->capture.cloud));
      const SafeCentres wide = safe_centres(*world, tool_disc, *c2);
      r.centres.tool_disc_m = tool_disc.disc_radius_m;
      r.centres.safe_in_view_tool_disc = wide.safe_in_view;
    }
  }
  for (int view = 1; view <= 2; ++view)
    if (const CaptureOutcome* c = m.capture(view))
      r.flat_cells.add(capture_cell_confusion(*world, *c, CellTruthLimits{}, seed, view));
  if (m.fused_map && m.capture(1) && m.capture(2)) {
    const std::vector<std::uint8_t> seen =
        fused_cells_seen(*m.fused_map, *m.capture(1), *m.capture(2));
    r.map_cells = capture_cell_confusion(*world, *m.fused_map, CellTruthLimits{}, seed,
                                         kFusedCaptureIndex, &seen);
  }
  return r;
}

// A number for the table; "-" when unknown or infinite.
std::string num(double v, const char* format = "%.3f") {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string refusal_text(const SiteRow& r) {
  const std::string resurveyed =
      r.resurveys > 0 ? "after " + std::to_string(r.resurveys) + " re-survey(s)" : "";
  if (!r.refused()) return resurveyed;
  if (r.centres.safe_in_view < 0) return "unknown";
  if (r.centres.safe_in_view == 0) return "correct";
  const std::string verdict = r.centres.safe_analysed > 0 ? "false" : "false (left band only)";
  return r.centres.safe_in_view_tool_disc == 0 ? verdict + ", correct with the tool's disc"
                                               : verdict;
}

void print_header() {
  std::printf(
      "seed  outcome       site_x_m  site_y_m  safe  slope_deg  step_m  cable_m  tool_m  "
      "error_m  tilt_deg  td_off_m  td_safe  under_cable  flat_rej%%  no_pts%%  unsafe_acc  "
      "refusal\n");
}

void print_row(const SiteRow& r) {
  const bool c = r.chosen;
  std::printf(
      "%4llu  %-12s  %8s  %8s  %-4s  %9s  %6s  %7s  %6s  %7s  %8s  %8s  %-7s  %-11s  %9.1f  %7.1f  "
      "%10d  %s\n",
      (unsigned long long)r.seed, r.outcome.c_str(), num(r.x_m).c_str(), num(r.y_m).c_str(),
      c ? (r.truth.safe ? "yes" : "no") : "-", num(r.truth.slope_deg, "%.1f").c_str(),
      num(r.truth.step_m).c_str(),
      c && std::isinf(r.truth.cable_distance_m) ? "none" : num(r.truth.cable_distance_m).c_str(),
      c && std::isinf(r.tool_cable_m) ? "none" : num(r.tool_cable_m).c_str(),
      num(r.error_m(), "%+.3f").c_str(), num(r.tilt_deg, "%.1f").c_str(),
      num(r.touchdown_offset_m).c_str(),
      r.touched_down ? (r.touchdown_truth.safe ? "yes" : "no") : "-",
      c ? (r.under_cable ? "yes" : "no") : "-", r.flat_cells.flat_rejected_percent(),
      r.flat_cells.without_points_percent(), r.flat_cells.unsafe_accepted, refusal_text(r).c_str());
}

struct Totals {
  int missions = 0, chosen = 0, safe = 0, under_cable = 0, tilted = 0;
  int refusals = 0, correct_refusals = 0, false_in_view = 0, false_analysed = 0;
  int correct_with_tool_disc = 0;     // refusals with no safe centre for the tool's disc
  int resurveyed = 0, resurveys = 0;  // missions that re-surveyed, re-surveys in all
  double tool_disc_m = kNaN;
  int tool_saw_no_cable = 0;     // a true elevated cable, none seen by the tool
  std::vector<double> errors_m;  // tool - truth where both are finite
  double median_error_m = kNaN, p95_abs_error_m = kNaN;
  double max_error_m = kNaN;     // the most positive error
  double largest_over_m = kNaN;  // max_error_m when positive (an over-estimate)
  int over_estimates = 0;
  std::vector<double> touchdown_offsets_m, scatter_allowances_m;
  int touchdowns = 0, touchdowns_safe = 0;  // judged at the touch-down point
  int over_allowance = 0;                   // offset beyond the tool's allowance
  CellConfusion cells;
  CellConfusionTotals flat_cells, map_cells;
};

void add_refusal(const SiteRow& r, Totals* t) {
  if (!r.refused()) return;
  ++t->refusals;
  t->correct_refusals += r.centres.safe_in_view == 0;
  t->false_in_view += r.centres.safe_in_view > 0;
  t->false_analysed += r.centres.safe_analysed > 0;
  t->correct_with_tool_disc += r.centres.safe_in_view_tool_disc == 0;
  if (std::isfinite(r.centres.tool_disc_m)) t->tool_disc_m = r.centres.tool_disc_m;
}

void add_cable_error(const SiteRow& r, Totals* t) {
  if (!r.chosen || !std::isfinite(r.truth.cable_distance_m)) return;
  if (std::isinf(r.tool_cable_m)) ++t->tool_saw_no_cable;
  if (std::isfinite(r.tool_cable_m)) t->errors_m.push_back(r.error_m());
}

void add_touchdown(const SiteRow& r, Totals* t) {
  if (!r.touched_down) return;
  ++t->touchdowns;
  t->touchdowns_safe += r.touchdown_truth.safe;
  if (!std::isfinite(r.touchdown_offset_m)) return;
  t->touchdown_offsets_m.push_back(r.touchdown_offset_m);
  t->scatter_allowances_m.push_back(r.scatter_allowance_m);
  t->over_allowance += r.touchdown_offset_m > r.scatter_allowance_m;
}

// Median of the signed errors, 95th percentile of |error| (nearest rank),
// the most positive error (an over-estimate when positive).
void summarise_errors(Totals* t) {
  std::vector<double> e = t->errors_m, a;
  if (e.empty()) return;
  std::sort(e.begin(), e.end());
  const std::size_t n = e.size();
  t->median_error_m = n % 2 ? e[n / 2] : 0.5 * (e[n / 2 - 1] + e[n / 2]);
  for (double v : e) a.push_back(std::abs(v)), t->over_estimates += v > 0;
  std::sort(a.begin(), a.end());
  t->p95_abs_error_m = a[std::size_t(std::ceil(0.95 * double(n))) - 1];
  t->max_error_m = e.back();
  if (e.back() > 0) t->largest_over_m = e.back();
}

Totals totals_of(const std::vector<SiteRow>& rows) {
  Totals t;
  for (const SiteRow& r : rows) {
    ++t.missions;
    t.chosen += r.chosen;
    t.safe += r.chosen && r.truth.safe;
    t.under_cable += r.chosen && r.under_cable;
    t.tilted += r.touched_down && r.tilt_deg > kTiltLimitDeg;
    add_refusal(r, &t);
    t.resurveyed += r.resurveys > 0;
    t.resurveys += r.resurveys;
    add_cable_error(r, &t);
    add_touchdown(r, &t);
    t.cells.add(r.cells);
    t.flat_cells.add(r.flat_cells);
    t.map_cells.add(r.map_cells);
  }
  summarise_errors(&t);
  return t;
}

void print_cable_error(const Totals& t) {
  std::printf(
      "tool cable distance error (tool - truth) over %zu sites: median %s m, 95th percentile "
      "|error| %s m, ",
      t.errors_m.size(), num(t.median_error_m, "%+.3f").c_str(), num(t.p95_abs_error_m).c_str());
  if (t.over_estimates > 0)
    std::printf("largest over-estimate %s m (%d over-estimates)",
                num(t.largest_over_m, "%+.3f").c_str(), t.over_estimates);
  else
    std::printf("no over-estimate (largest error %s m)", num(t.max_error_m, "%+.3f").c_str());
  std::printf("; tool saw no cable at %d sites with one\n", t.tool_saw_no_cable);
}

void print_touchdowns(const Totals& t, double sway_deg) {
  const std::vector<double>& o = t.touchdown_offsets_m;
  std::printf(
      "touch-down offset from the site centre over %zu touch-downs: median %s m, 95th percentile "
      "%s m, largest %s m; the tool's allowance (hover height above the site x tan %.1f deg) "
      "%s m (median): %d beyond it\n",
      o.size(), num(percentile(o, 0.5)).c_str(), num(percentile(o, 0.95)).c_str(),
      num(percentile(o, 1.0)).c_str(), sway_deg,
      num(percentile(t.scatter_allowances_m, 0.5)).c_str(), t.over_allowance);
  std::printf("touch-downs truly safe at the touch-down point: %d of %d\n", t.touchdowns_safe,
              t.touchdowns);
}

void print_confusion(const CellConfusion& c) {
  std::printf("view 2 cells (valid)   truly traversable  not\n");
  std::printf("  acceptable           %17d  %d\n  unacceptable         %17d  %d\n",
              c.acceptable_traversable, c.acceptable_not, c.unacceptable_traversable,
              c.unacceptable_not);
}

// Issue 11's measures over every cell of both views.
void print_flat_cells(const CellConfusionTotals& f, bool list_unsafe,
                      const char* what = "cells of both views") {
  const CellTruthLimits lim;
  std::printf(
      "%s (truth over each cell's footprint; flat: true slope <= the "
      "analysis' limit and residual <= %.2f m; clearly unsafe: slope > %.0f deg or residual > "
      "%.2f m):\n",
      what, lim.flat_step_m, lim.unsafe_slope_deg, lim.unsafe_step_m);
  std::printf("  truly flat cells with points judged unacceptable: %d of %d (%.1f%%)\n",
              f.flat_rejected, f.flat_with_points, f.flat_rejected_percent());
  std::printf("  cells without points: %d of %d (%.1f%% of the analysed area); truly flat: %d\n",
              f.cells_without_points, f.cells, f.without_points_percent(),
              f.flat - f.flat_with_points);
  std::printf("  clearly unsafe cells judged acceptable: %d (of %d with points)\n",
              f.unsafe_accepted, f.unsafe_with_points);
  const auto pct = [&](int n) { return f.flat_rejected ? 100.0 * n / f.flat_rejected : 0.0; };
  std::printf("  flat rejections by the test that failed:");
  for (int k = 1; k < kCellVerdictCount; ++k)
    std::printf("%s %s %d (%.0f%%)", k > 1 ? "," : "", cell_verdict_name(CellVerdict(k)),
                f.flat_rejected_by[std::size_t(k)], pct(f.flat_rejected_by[std::size_t(k)]));
  std::printf(
      "\n  ... and where (overlapping): under %.0f points %d (%.0f%%), beside a cell "
      "without points or the image edge %d (%.0f%%), within %.2f m of a cable %d (%.0f%%)\n",
      lim.partial_points, f.rejected_partial, pct(f.rejected_partial), f.rejected_beside_empty,
      pct(f.rejected_beside_empty), lim.near_cable_m, f.rejected_near_cable,
      pct(f.rejected_near_cable));
  std::printf(
      "  level cells (true slope < 1 deg), measured slope: median %s, p90 %s deg; over the "
      "noise model's sigma: median %s, p90 %s (independent noise: 1.18, 2.15)\n",
      num(percentile(f.level_slope_deg, 0.5), "%.2f").c_str(),
      num(percentile(f.level_slope_deg, 0.9), "%.2f").c_str(),
      num(percentile(f.level_slope_over_sigma, 0.5), "%.2f").c_str(),
      num(percentile(f.level_slope_over_sigma, 0.9), "%.2f").c_str());
  if (!list_unsafe) return;
  for (const UnsafeAccepted& u : f.unsafe)
    std::printf(
        "  unsafe accepted: seed %llu view %d cell (%d, %d) %d points, true slope %.1f deg "
        "step %.3f m, measured slope %.1f deg\n",
        (unsigned long long)u.seed, u.view, u.row, u.col, u.points, u.true_slope_deg, u.true_step_m,
        u.slope_deg);
}

void print_totals(const Totals& t, const SiteTruthRule& rule, double sway_deg, bool list_unsafe) {
  std::printf("\nmissions: %d\nsites chosen: %d\n", t.missions, t.chosen);
  std::printf("truly safe sites: %d of %d chosen (%.1f%%)\n", t.safe, t.chosen,
              t.chosen ? 100.0 * t.safe / t.chosen : 0.0);
  std::printf("sites under a cable (true distance < %.2f m): %d\n", rule.disc_radius_m,
              t.under_cable);
  std::printf("touchdowns tilted over %.0f deg: %d\n", kTiltLimitDeg, t.tilted);
  print_touchdowns(t, sway_deg);
  std::printf(
      "refusals (no_safe_site): %d: correct %d, false %d in view (%d in the analysed part)\n",
      t.refusals, t.correct_refusals, t.false_in_view, t.false_analysed);
  if (t.refusals > 0 && std::isfinite(t.tool_disc_m))
    std::printf("  judged with the tool's disc (%.2f m: footprint, margin and sway): correct %d\n",
                t.tool_disc_m, t.correct_with_tool_disc);
  if (t.resurveys > 0)
    std::printf("re-surveys (--resurveys): %d missions re-surveyed, %d re-surveys in all\n",
                t.resurveyed, t.resurveys);
  print_cable_error(t);
  print_confusion(t.cells);
  print_flat_cells(t.flat_cells, list_unsafe);
  if (t.map_cells.cells > 0)
    print_flat_cells(t.map_cells, list_unsafe, "cells of the fused map that either view saw");
}

// Infinity and unknowns as null.
nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

nlohmann::json confusion_json(const CellConfusion& c) {
  return {{"acceptable_truly_traversable", c.acceptable_traversable},
          {"acceptable_not_traversable", c.acceptable_not},
          {"unacceptable_truly_traversable", c.unacceptable_traversable},
          {"unacceptable_not_traversable", c.unacceptable_not}};
}

nlohmann::json flat_cells_json(const CellConfusionTotals& f) {
  nlohmann::json by = nlohmann::json::object();
  for (int k = 1; k < kCellVerdictCount; ++k)
    by[cell_verdict_name(CellVerdict(k))] = f.flat_rejected_by[std::size_t(k)];
  return {{"cells", f.cells},
          {"cells_without_points", f.cells_without_points},
          {"cells_without_points_percent", f.without_points_percent()},
          {"truly_flat", f.flat},
          {"truly_flat_with_points", f.flat_with_points},
          {"truly_flat_rejected", f.flat_rejected},
          {"truly_flat_rejected_percent", f.flat_rejected_percent()},
          {"flat_rejected_by_test", by},
          {"flat_rejected_under_300_points", f.rejected_partial},
          {"flat_rejected_beside_empty_or_edge", f.rejected_beside_empty},
          {"flat_rejected_near_cable", f.rejected_near_cable},
          {"clearly_unsafe_with_points", f.unsafe_with_points},
          {"clearly_unsafe_accepted", f.unsafe_accepted}};
}

nlohmann::json row_json(const SiteRow& r) {
  nlohmann::json site = nullptr, touchdown = nullptr, refusal = nullptr;
  if (r.chosen)
    site = {{"row", r.row},
            {"col", r.col},
            {"recommended", r.recommended},
            {"world_m", {r.x_m, r.y_m}}};
  if (r.touched_down)
    touchdown = {{"touchdown_m", {r.touchdown_m.x(), r.touchdown_m.y(), r.touchdown_m.z()}},
                 {"tilt_deg", r.tilt_deg},
                 {"touchdown_offset_m", finite_or_null(r.touchdown_offset_m)}};
  if (r.refused()) refusal = refusal_text(r);
  const nlohmann::json touchdown_safe =
      r.touched_down ? nlohmann::json(r.touchdown_truth.safe) : nullptr;
  return {{"seed", r.seed},
          {"outcome", r.outcome},
          {"resurveys", r.resurveys},
          {"site", site},
          {"truly_safe", r.chosen ? nlohmann::json(r.truth.safe) : nullptr},
          {"slope_deg", finite_or_null(r.truth.slope_deg)},
          {"step_m", finite_or_null(r.truth.step_m)},
          {"cable_distance_m", finite_or_null(r.truth.cable_distance_m)},
          {"tool_cable_distance_m", finite_or_null(r.tool_cable_m)},
          {"cable_distance_error_m", finite_or_null(r.error_m())},
          {"sim_truth", touchdown},
          {"tilt_deg", finite_or_null(r.tilt_deg)},
          {"touchdown_offset_m", finite_or_null(r.touchdown_offset_m)},
          {"scatter_allowance_m", finite_or_null(r.scatter_allowance_m)},
          {"touchdown_truly_safe", touchdown_safe},
          {"touchdown_slope_deg", finite_or_null(r.touchdown_truth.slope_deg)},
          {"touchdown_step_m", finite_or_null(r.touchdown_truth.step_m)},
          {"touchdown_cable_distance_m", finite_or_null(r.touchdown_truth.cable_distance_m)},
          {"under_cable", r.chosen ? nlohmann::json(r.under_cable) : nullptr},
          {"refusal", refusal},
          {"candidate_centres_in_view", r.centres.in_view},
          {"safe_centres_in_view", r.centres.safe_in_view},
          {"candidate_centres_analysed", r.centres.analysed},
          {"safe_centres_analysed", r.centres.safe_analysed},
          {"safe_centres_in_view_tool_disc", r.centres.safe_in_view_tool_disc},
          {"cells", confusion_json(r.cells)},
          {"cells_both_views", flat_cells_json(r.flat_cells)},
          {"cells_fused_map", flat_cells_json(r.map_cells)}};
}

nlohmann::json totals_json(const Totals& t) {
  return {{"missions", t.missions},
          {"sites_chosen", t.chosen},
          {"truly_safe_sites", t.safe},
          {"truly_safe_percent", t.chosen ? 100.0 * t.safe / t.chosen : 0.0},
          {"sites_under_cable", t.under_cable},
          {"touchdowns_tilted_over_10_deg", t.tilted},
          {"touchdowns", t.touchdowns},
          {"touchdowns_truly_safe", t.touchdowns_safe},
          {"touchdown_offset_median_m", finite_or_null(percentile(t.touchdown_offsets_m, 0.5))},
          {"touchdown_offset_p95_m", finite_or_null(percentile(t.touchdown_offsets_m, 0.95))},
          {"touchdown_offset_max_m", finite_or_null(percentile(t.touchdown_offsets_m, 1.0))},
          {"scatter_allowance_median_m", finite_or_null(percentile(t.scatter_allowances_m, 0.5))},
          {"touchdowns_beyond_allowance", t.over_allowance},
          {"refusals", t.refusals},
          {"resurveyed_missions", t.resurveyed},
          {"resurveys", t.resurveys},
          {"correct_refusals", t.correct_refusals},
          {"false_refusals_in_view", t.false_in_view},
          {"correct_refusals_with_tool_disc", t.correct_with_tool_disc},
          {"false_refusals_in_analysed_part", t.false_analysed},
          {"cable_error_sites", t.errors_m.size()},
          {"cable_error_median_m", finite_or_null(t.median_error_m)},
          {"cable_error_p95_abs_m", finite_or_null(t.p95_abs_error_m)},
          {"cable_max_error_m", finite_or_null(t.max_error_m)},
          {"cable_largest_over_estimate_m", finite_or_null(t.largest_over_m)},
          {"cable_over_estimates", t.over_estimates},
          {"tool_saw_no_cable", t.tool_saw_no_cable},
          {"cells", confusion_json(t.cells)},
          {"cells_both_views", flat_cells_json(t.flat_cells)},
          {"cells_fused_map", flat_cells_json(t.map_cells)}};
}

nlohmann::json rule_json(const SiteTruthRule& rule) {
  return {
      {"disc_radius_m", rule.disc_radius_m}, {"max_slope_deg", rule.max_slope_deg},
      {"max_step_m", rule.max_step_m},       {"min_cable_distance_m", rule.min_cable_distance_m},
      {"sample_m", rule.sample_m},           {"candidate_step_m", kCandidateStepM}};
}

int run_sites_experiment(const SitesExperimentOptions& o) {
  if (Status s = check_output_paths({o.json_out}); !s) return fail_bad_input(s.error().message);
  Expected<SeedRange> seeds = parse_seed_range(o.seeds);
  if (!seeds) return fail_bad_input(seeds.error().message);
  Expected<sim::World> world = build_sim_world({o.scene, seeds->first, false});
  if (!world) return fail_bad_input(world.error().message);
  const SiteTruthRule rule = site_truth_rule_for_robot(*world);
  AnalysisParams params;
  if (!o.params_file.empty()) {
    Expected<AnalysisParams> loaded = load_analysis_params(o.params_file);
    if (!loaded) return fail_bad_input(loaded.error().message);
    params = *loaded;
  }
  std::vector<SiteRow> rows;
  print_header();
  for (std::uint64_t seed = seeds->first; seed <= seeds->last; ++seed) {
    std::fprintf(stderr, "mission %llu of %llu: %s seed %llu\n",
                 (unsigned long long)(seed - seeds->first + 1),
                 (unsigned long long)(seeds->last - seeds->first + 1), o.scene.c_str(),
                 (unsigned long long)seed);
    auto r = run_seed(o, params, seed);
    if (!r) return fail_bad_input(r.error().message);
    print_row(*r);
    std::fflush(stdout);
    rows.push_back(std::move(r).value());
  }
  const Totals t = totals_of(rows);
  print_totals(t, rule, params.site.sway_deg, o.list_unsafe);
  if (o.json_out.empty()) return kExitOk;
  nlohmann::json missions = nlohmann::json::array();
  for (const SiteRow& r : rows) missions.push_back(row_json(r));
  const nlohmann::json j = {
      {"scene", o.scene},        {"seeds", {seeds->first, seeds->last}},
      {"rule", rule_json(rule)}, {"analysis", analysis_params_to_json(params)},
      {"missions", missions},    {"totals", totals_json(t)}};
  if (Status s = write_json(o.json_out, j); !s) return fail_bad_input(s.error().message);
  return kExitOk;
}

const RegisterCommand kExperimentSites{
    "experiment-sites",
    "Is the site a headless mission chooses truly safe for the robot (simulator's truth)?",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<SitesExperimentOptions>();
      sub.add_option("--scene", o->scene,
                     "scene name in assets/scenes (mission_default, pallet_site, crossing_cables, "
                     "cable_parallel, flat_no_cables, ground_cable) or a JSON file")
          ->capture_default_str();
      sub.add_option("--seeds", o->seeds, "simulator seeds: N or A-B")->capture_default_str();
      sub.add_option("--json", o->json_out, "write the missions and totals as JSON");
      sub.add_option("--resurveys", o->resurveys,
                     "when no site passes, the scripted operator re-surveys over the place that "
                     "came nearest, up to N times")
          ->capture_default_str()
          ->check(CLI::Range(0, 10));
      sub.add_option("--params", o->params_file,
                     "analysis parameters (JSON, as ~/.config/nadir/analysis.json)");
      sub.add_flag("--list-unsafe", o->list_unsafe,
                   "print every clearly unsafe cell judged acceptable");
      return [o] { return run_sites_experiment(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
