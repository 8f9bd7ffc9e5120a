// Parsing of matcher settings specs for the stereo experiments and benchmarks.
#include "engine/stereo/stereo_settings.h"

#include <optional>
#include <sstream>

namespace nadir {
namespace {

const char* mode_name(SgbmMode m) {
  switch (m) {
    case SgbmMode::ThreeWay:
      return "3way";
    case SgbmMode::EightPaths:
      return "8path";
    case SgbmMode::FourPaths:
      return "4path";
    case SgbmMode::FivePaths:
      break;
  }
  return "5path";
}

std::string spec_of(const StereoParams& p) {
  std::ostringstream s;
  s << "alg=" << (p.algorithm == StereoAlgorithm::BM ? "bm" : "sgbm")
    << ";mode=" << mode_name(p.sgbm_mode) << ";band=" << int(p.recover_left_band)
    << ";block=" << p.block_size << ";p1=" << p.p1_per_pixel << ";p2=" << p.p2_per_pixel
    << ";uniq=" << p.uniqueness_ratio << ";speckle=" << p.speckle_window_size
    << ";speckle_range=" << p.speckle_range << ";lr=" << p.lr_max_diff_px;
  return s.str();
}

Status apply(NamedStereoSettings& s, const std::string& key, const std::string& value) {
  StereoParams& p = s.params;
  if (key == "near" || key == "far") {
    double v = 0;
    std::size_t used = 0;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != value.size() || !(v > 0 && v < 1000))
      return Error{key + "=" + value + ": expected a depth in metres"};
    (key == "near" ? s.near_m : s.far_m) = v;
    return Ok{};
  }
  if (key == "alg") {
    if (value != "sgbm" && value != "bm") return Error{"alg must be sgbm or bm"};
    p.algorithm = value == "bm" ? StereoAlgorithm::BM : StereoAlgorithm::SGBM;
    return Ok{};
  }
  if (key == "mode") {
    if (value == "5path")
      p.sgbm_mode = SgbmMode::FivePaths;
    else if (value == "3way")
      p.sgbm_mode = SgbmMode::ThreeWay;
    else if (value == "8path")
      p.sgbm_mode = SgbmMode::EightPaths;
    else if (value == "4path")
      p.sgbm_mode = SgbmMode::FourPaths;
    else
      return Error{"mode must be 5path, 3way, 8path or 4path"};
    return Ok{};
  }
  int v = 0;
  std::size_t used = 0;
  try {
    v = std::stoi(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size()) return Error{key + "=" + value + ": not an integer"};
  if (key == "band")
    p.recover_left_band = v != 0;
  else if (key == "block")
    p.block_size = v;
  else if (key == "p1")
    p.p1_per_pixel = v;
  else if (key == "p2")
    p.p2_per_pixel = v;
  else if (key == "uniq")
    p.uniqueness_ratio = v;
  else if (key == "speckle")
    p.speckle_window_size = v;
  else if (key == "speckle_range")
    p.speckle_range = v;
  else if (key == "lr")
    p.lr_max_diff_px = v;
  else
    return Error{"unknown setting '" + key + "'"};
  return Ok{};
}

// A named base: the mission's defaults, the settings up to issue 16, or a
// matcher for checking a rig on a chessboard (all eight paths, a large
// window and strong smoothing fill the squares' flat insides, which the
// mission's matcher leaves noisy; README, "A real stereo rig").
std::optional<StereoParams> named_stereo_params(const std::string& name) {
  StereoParams p;
  if (name == "chosen") return p;
  if (name == "before") {
    p.sgbm_mode = SgbmMode::FivePaths;
    p.recover_left_band = false;
    p.block_size = 5;
    p.uniqueness_ratio = 10;
    return p;
  }
  if (name == "chessboard") {
    p.sgbm_mode = SgbmMode::EightPaths;
    p.block_size = 9;
    p.p1_per_pixel = 24;
    p.p2_per_pixel = 128;
    return p;
  }
  return std::nullopt;
}

}  // namespace

Expected<NamedStereoSettings> parse_stereo_settings(const std::string& text) {
  NamedStereoSettings s;
  s.name = text;
  std::stringstream ss(text);
  std::string item;
  for (bool first = true; std::getline(ss, item, ';'); first = false) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) {
      auto named = first ? named_stereo_params(item) : std::nullopt;
      if (!named)
        return Error{"'" + item +
                     "': expected a name first (chosen, before, chessboard) or key=value"};
      s.params = *named;
      continue;
    }
    if (Status st = apply(s, item.substr(0, eq), item.substr(eq + 1)); !st) return st.error();
  }
  if (Status st = validate_stereo_params(s.params); !st) return st.error();
  s.spec = spec_of(s.params);
  if (s.near_m > 0) s.spec += ";near=" + std::to_string(s.near_m).substr(0, 4);
  if (s.far_m > 0) s.spec += ";far=" + std::to_string(s.far_m).substr(0, 4);
  return s;
}

StereoParams mission_stereo_params(const StereoCalibration& calib, double altitude_m,
                                   const NamedStereoSettings& settings) {
  const double near_m = settings.near_m > 0 ? settings.near_m : 0.8;
  const double far_m = settings.far_m > 0 ? settings.far_m : altitude_m + 0.7;
  return stereo_params_for_depth_range(calib, near_m, far_m, settings.params);
}

}  // namespace nadir
