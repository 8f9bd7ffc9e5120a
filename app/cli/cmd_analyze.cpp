// nadir-cli analyze: the deployment-site analysis of one point cloud file.
#include <memory>

#include "app/cli/analysis_io.h"
#include "app/cli/command_registry.h"
#include "engine/analysis/analysis_json.h"
#include "engine/analysis/site_overlay.h"
#include "engine/image/image_io.h"

namespace nadir::cli {
namespace {

struct AnalyzeOptions {
  std::string input;
  std::string params;
  std::string json_out;
  std::string overlay_out;
};

int run_analyze(const AnalyzeOptions& o) {
  if (Status s = check_output_paths({o.json_out, o.overlay_out}); !s)
    return fail_bad_input(s.error().message);
  auto params = load_params_or_default(o.params);
  if (!params) return fail_bad_input(params.error().message);
  auto input = load_input_cloud(o.input);
  if (!input) return fail_bad_input(input.error().message);
  const PointCloud& cloud = input->loaded.cloud;
  const SiteAnalysis analysis = analyze_cloud(cloud, *params);
  // Files first, stdout last: nothing is reported before an error.
  if (!o.overlay_out.empty()) {
    if (Status s = write_png(o.overlay_out, draw_site_overlay(cloud, analysis)); !s)
      return fail_bad_input(s.error().message);
  }
  if (!o.json_out.empty()) {
    nlohmann::json json = site_analysis_to_json(
        analysis, cloud, {o.input, std::string(cloud_format_name(input->loaded.format))}, *params);
    json["timings_ms"]["load"] = input->load_ms;
    if (Status s = write_json(o.json_out, json); !s) return fail_bad_input(s.error().message);
  }
  // With --json - stdout is the JSON's alone.
  if (o.json_out != "-") print_analysis_summary(stdout, o.input, *input, analysis);
  return kExitOk;
}

const RegisterCommand kAnalyze{
    "analyze", "Analyse a point cloud: planes, traversable regions, site, cables",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<AnalyzeOptions>();
      sub.add_option("FILE", o->input, "point cloud (thesis .ppm or .ply)")->required();
      sub.add_option("--params", o->params,
                     "analysis parameters (JSON); thesis defaults otherwise");
      sub.add_option("--json", o->json_out,
                     "write the analysis as JSON to a file, or - for stdout");
      sub.add_option("--overlay", o->overlay_out, "write the overlay picture (PNG)");
      return [o] { return run_analyze(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
