// Shared steps of the analysis commands: loading a cloud and parameters,
// printing the human summary, writing JSON with clear errors (images:
// engine/image's write_png).
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "engine/analysis/site_analysis.h"
#include "engine/cloud/cloud_file.h"

namespace nadir::cli {

struct LoadedInput {
  LoadedCloud loaded;
  double load_ms = 0;
};

// Each returns the error already phrased for stderr.
Expected<LoadedInput> load_input_cloud(const std::string& path);
Expected<AnalysisParams> load_params_or_default(const std::string& path_or_empty);

// "-" writes to stdout. Strings that are not UTF-8 (file names) are written
// with U+FFFD in place of the bad bytes instead of failing; `indent` as
// nlohmann::json::dump.
Status write_json(const std::string& path, const nlohmann::json& json, int indent = 1);
// Refuses, before any work, an output path that holds a directory, FIFO or
// device (empty paths and "-" are skipped).
Status check_output_paths(std::initializer_list<std::string> paths);
// Creates the output directory if need be and checks that it can be
// written, before the work that fills it.
Status prepare_out_dir(const std::string& out_dir);

// The few lines an operator reads first: points, density, acceptable cells,
// largest region, site, cables, timings. Reports go to stdout, after every
// output is written, so an error is always the only line on stderr.
void print_analysis_summary(std::FILE* out, const std::string& path, const LoadedInput& input,
                            const SiteAnalysis& analysis);

}  // namespace nadir::cli
