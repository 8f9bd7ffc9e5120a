// nadir-cli camera-sizing: the range at which the robot's tag still spans
// enough pixels to decode, over the thesis' Table 4.3 grid, beside its
// measured ARToolKit ranges.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/cli/analysis_io.h"
#include "app/cli/buffered_report.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "engine/common/file_bytes.h"
#include "engine/experiments/camera_sizing.h"
#include "engine/tracking/tag_detector.h"

namespace nadir::cli {
namespace {

using nlohmann::json;

struct SizingOptions {
  double tag_size_m = 0.305;
  double min_px = kMinDecodeDetectionEdgePx;
  std::string json_out;
};

int run(const SizingOptions& opt) {
  if (Status s = check_output_paths({opt.json_out}); !s) return fail_bad_input(s.error().message);
  // The table goes to stdout at the end, unless the JSON does.
  BufferedReport report;
  std::FILE* table = report.file();
  std::fprintf(table,
               "Tag %.3f m across its detection edge, resolvable at %.1f px (measured decode "
               "threshold of %s, no decimation)\n",
               opt.tag_size_m, opt.min_px, TagDetectorParams{}.family.c_str());
  std::fprintf(table, "%-11s %9s %11s %13s %13s %9s\n", "resolution", "hfov_deg", "predicted_m",
               "thesis_S.D._m", "thesis_V.D._m", "ratio_SD");
  json rows = json::array();
  for (const ThesisSizingCell& c : thesis_table_4_3()) {
    const double range_m =
        range_for_tag_pixels_m(c.width_px, c.hfov_deg, opt.tag_size_m, opt.min_px);
    const std::string res = std::to_string(c.width_px) + "x" + std::to_string(c.height_px);
    std::fprintf(table, "%-11s %9.1f %11.1f %13.0f %13.0f %9.2f\n", res.c_str(), c.hfov_deg,
                 range_m, c.static_range_m, c.vibration_range_m, range_m / c.static_range_m);
    rows.push_back({{"width", c.width_px},
                    {"height", c.height_px},
                    {"hfov_deg", c.hfov_deg},
                    {"predicted_range_m", range_m},
                    {"thesis_static_range_m", c.static_range_m},
                    {"thesis_vibration_range_m", c.vibration_range_m}});
  }
  std::fprintf(
      table,
      "Predicted: decoding range of a centred, face-on tag (pinhole). The thesis' "
      "figures are ARToolKit measurements (tag ~8.7 px wide). Tracking the robot from close by "
      "keeps it much farther: nadir-cli experiment-tracking-range.\n");
  if (opt.json_out.empty()) {
    report.print_to(stdout);
    return kExitOk;
  }
  const json out = {{"tag_size_m", opt.tag_size_m},
                    {"min_px", opt.min_px},
                    {"family", TagDetectorParams{}.family},
                    {"rows", rows}};
  if (Status s = write_json(opt.json_out, out, 2); !s) return fail_bad_input(s.error().message);
  if (opt.json_out != "-") report.print_to(stdout);
  return kExitOk;
}

const RegisterCommand kRegister{
    "camera-sizing",
    "Range at which the robot's tag stays resolvable, by resolution and field of view",
    [](CLI::App& sub) -> std::function<int()> {
      auto opt = std::make_shared<SizingOptions>();
      sub.add_option("--tag-size-m", opt->tag_size_m, "Edge between the detection corners, m")
          ->capture_default_str()
          ->check(positive_up_to(100));
      sub.add_option("--min-px", opt->min_px, "Pixels the edge must span to decode")
          ->capture_default_str()
          ->check(positive_up_to(10000));
      sub.add_option("--json", opt->json_out, "Write the table as JSON to OUT, or '-'");
      return [opt] { return run(*opt); };
    }};

}  // namespace
}  // namespace nadir::cli
