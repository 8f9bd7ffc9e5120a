// nadir-cli compare: cables of two captures taken before and after the UAV's
// rotation, matched across the views; unmatched ones are hidden cables.
#include <cstdio>
#include <memory>

#include "app/cli/analysis_io.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "engine/analysis/analysis_json.h"

namespace nadir::cli {
namespace {

struct CompareOptions {
  std::string first, second, params, json_out;
  std::optional<double> rotation_deg;
  std::optional<double> tolerance_deg;
};

nlohmann::json view_json(const std::string& path, const SiteAnalysis& a) {
  nlohmann::json cables = nlohmann::json::array();
  for (const Cable& c : a.cables.cables) cables.push_back(cable_to_json(c));
  return {{"path", path}, {"cables", cables}};
}

void print_comparison(std::FILE* out, const CableViewComparison& cmp, const SiteAnalysis& first,
                      const SiteAnalysis& second, const CableMatchParams& match) {
  std::fprintf(out,
               "cables: %zu in the first view, %zu in the second (expected rotation %.1f deg, "
               "tolerance %.1f deg)\n",
               first.cables.cables.size(), second.cables.cables.size(), match.expected_rotation_deg,
               match.tolerance_deg);
  for (const CableMatch& m : cmp.matches)
    std::fprintf(out, "  matched: %.1f deg -> %.1f deg (off by %.1f deg)\n",
                 first.cables.cables[std::size_t(m.first_index)].orientation_deg,
                 second.cables.cables[std::size_t(m.second_index)].orientation_deg,
                 m.orientation_error_deg);
  for (const HiddenCable& h : cmp.hidden)
    std::fprintf(out,
                 "  HIDDEN CABLE: seen at %.1f deg in view %d only; expected at %.1f deg in "
                 "view %d\n",
                 h.orientation_deg, h.view, h.expected_orientation_deg, h.view == 1 ? 2 : 1);
  if (cmp.hidden.empty()) std::fprintf(out, "  no hidden cable\n");
}

int run_compare(const CompareOptions& o) {
  if (Status s = check_output_paths({o.json_out}); !s) return fail_bad_input(s.error().message);
  auto params = load_params_or_default(o.params);
  if (!params) return fail_bad_input(params.error().message);
  if (o.rotation_deg) params->matching.expected_rotation_deg = *o.rotation_deg;
  if (o.tolerance_deg) params->matching.tolerance_deg = *o.tolerance_deg;
  auto first = load_input_cloud(o.first);
  if (!first) return fail_bad_input(first.error().message);
  auto second = load_input_cloud(o.second);
  if (!second) return fail_bad_input(second.error().message);
  const SiteAnalysis a = analyze_cloud(first->loaded.cloud, *params);
  const SiteAnalysis b = analyze_cloud(second->loaded.cloud, *params);
  const CableViewComparison cmp =
      compare_cable_views(a.cables.cables, b.cables.cables, params->matching);
  if (o.json_out.empty()) {
    print_comparison(stdout, cmp, a, b, params->matching);
    return kExitOk;
  }
  nlohmann::json matches = nlohmann::json::array(), hidden = nlohmann::json::array();
  for (const CableMatch& m : cmp.matches)
    matches.push_back({{"first", m.first_index},
                       {"second", m.second_index},
                       {"orientation_error_deg", m.orientation_error_deg}});
  for (const HiddenCable& h : cmp.hidden)
    hidden.push_back({{"view", h.view},
                      {"cable", h.cable_index},
                      {"orientation_deg", h.orientation_deg},
                      {"expected_orientation_deg", h.expected_orientation_deg}});
  const nlohmann::json json = {{"first", view_json(o.first, a)},
                               {"second", view_json(o.second, b)},
                               {"rotation_deg", params->matching.expected_rotation_deg},
                               {"tolerance_deg", params->matching.tolerance_deg},
                               {"matches", matches},
                               {"hidden", hidden}};
  if (Status s = write_json(o.json_out, json); !s) return fail_bad_input(s.error().message);
  if (o.json_out != "-") print_comparison(stdout, cmp, a, b, params->matching);
  return kExitOk;
}

const RegisterCommand kCompare{
    "compare", "Match the cables of two captures across the UAV's rotation",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<CompareOptions>();
      sub.add_option("FIRST", o->first, "cloud of the first capture")->required();
      sub.add_option("SECOND", o->second, "cloud of the second capture, after the rotation")
          ->required();
      sub.add_option("--rotation-deg", o->rotation_deg,
                     "expected change of cable orientation in the image (default 45)")
          ->check(finite_in(-360, 360));
      sub.add_option("--tolerance-deg", o->tolerance_deg, "match tolerance (default 20)")
          ->check(finite_in(0, 90));
      sub.add_option("--params", o->params, "analysis parameters (JSON)");
      sub.add_option("--json", o->json_out,
                     "write the comparison as JSON to a file, or - for stdout");
      return [o] { return run_compare(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
