// Shared steps of the analysis commands: loading a cloud and parameters,
// printing the human summary, writing JSON and images with clear errors.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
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

// "-" writes to stdout.
Status write_json(const std::string& path, const nlohmann::json& json);
Status write_png(const std::string& path, const cv::Mat& image);

// The few lines an operator reads first: points, density, acceptable cells,
// largest region, site, cables, timings.
void print_analysis_summary(const std::string& path, const LoadedInput& input,
                            const SiteAnalysis& analysis);

}  // namespace nadir::cli
