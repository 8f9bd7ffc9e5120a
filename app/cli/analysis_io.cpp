// Loading, summarising and writing for the analysis commands.
#include "app/cli/analysis_io.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "engine/common/file_bytes.h"
#include "engine/common/input_file.h"
#include "engine/common/printable_text.h"
#include "engine/common/stopwatch.h"

namespace nadir::cli {

Expected<LoadedInput> load_input_cloud(const std::string& path) {
  const Stopwatch watch;
  auto loaded = load_cloud(path);
  if (!loaded) return loaded.error();
  return LoadedInput{std::move(loaded).value(), watch.elapsed_ms()};
}

Expected<AnalysisParams> load_params_or_default(const std::string& path_or_empty) {
  if (path_or_empty.empty()) return AnalysisParams{};
  return load_analysis_params(path_or_empty);
}

Status write_json(const std::string& path, const nlohmann::json& json, int indent) {
  const std::string text =
      json.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  if (path == "-") {
    std::cout << text;
    std::cout.flush();
    return std::cout ? Status(Ok{}) : Status(Error{"stdout: write failed"});
  }
  return write_file_atomically(path, text);
}

Status check_output_paths(std::initializer_list<std::string> paths) {
  for (const std::string& p : paths)
    if (!p.empty() && p != "-")
      if (Status s = check_output_path(p); !s) return s;
  return Ok{};
}

void print_analysis_summary(std::FILE* out, const std::string& path, const LoadedInput& input,
                            const SiteAnalysis& a) {
  const PointCloud& cloud = input.loaded.cloud;
  const Traversability& t = a.traversability;
  std::size_t acceptable = 0;
  for (bool ok : t.acceptable) acceptable += ok;
  std::fprintf(out, "%s: %s, %zu points in %dx%d (%.1f %% matched), loaded in %.1f ms\n",
               printable_text(path).c_str(),
               std::string(cloud_format_name(input.loaded.format)).c_str(), cloud.points.size(),
               cloud.width, cloud.height, 100.0 * cloud.density(), input.load_ms);
  std::fprintf(out, "  grid %dx%d, %.0f points per cell, slope limit %.1f deg\n", a.grid.rows,
               a.grid.cols, a.grid.mean_points_per_cell, t.slope_limit_deg);
  std::fprintf(out, "  acceptable cells: %zu of %zu; %zu regions", acceptable, t.acceptable.size(),
               t.regions.size());
  if (t.largest_region >= 0) {
    const Region& largest = t.regions[std::size_t(t.largest_region)];
    std::fprintf(out, "; largest %.2f m2 (%zu cells)", largest.area_m2, largest.cells.size());
  }
  std::fprintf(out, "; %zu drop-offs\n", t.dropoffs.size());
  if (a.site.found)
    std::fprintf(out, "  site: cell row %d, col %d, clearance %.2f m\n", a.site.row, a.site.col,
                 a.site.clearance_m);
  else
    std::fprintf(out, "  site: none (%s)\n", a.site.reason.c_str());
  if (a.cables.cables.empty()) std::fprintf(out, "  cables: none detected\n");
  for (const Cable& c : a.cables.cables)
    std::fprintf(out, "  cable (%s): orientation %.1f deg, %d votes, %zu pixels\n",
                 c.cls == CableClass::Primary ? "primary" : "secondary", c.orientation_deg, c.votes,
                 c.pixels.size());
  std::fprintf(out, "  analysis %.1f ms (planes %.1f, traversability %.1f, cables %.1f)\n",
               a.timings.total_ms, a.timings.planes_ms, a.timings.traversability_ms,
               a.timings.cables_ms);
}

Status prepare_out_dir(const std::string& out_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir))
    return Error{out_dir + ": cannot create output directory" +
                 (ec ? ": " + ec.message() : std::string())};
  if (Status st = write_file_atomically(out_dir + "/.nadir-write-test", ""); !st)
    return Error{out_dir + ": output directory is not writable: " + st.error().message};
  fs::remove(out_dir + "/.nadir-write-test", ec);
  return Ok{};
}

}  // namespace nadir::cli
