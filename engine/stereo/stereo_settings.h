// Named matcher settings for the stereo experiments, benchmarks and the
// console's --stereo-settings: a name, "chosen" (the defaults now), "before"
// (the settings up to issue 16) or "chessboard" (for checking a rig on its
// calibration board), and/or keys such as
// "mode=3way;band=1;p2=32;speckle=100;block=5;uniq=10" (the name, if any,
// first; keys not given keep the name's values, else today's defaults);
// "near=1.0" / "far=3.0" replace the depth range matched over (metres).
#pragma once

#include <string>

#include "engine/common/expected.h"
#include "engine/stereo/stereo_pipeline.h"

namespace nadir {

struct NamedStereoSettings {
  std::string name, spec;  // spec: every setting spelled out, for the report
  StereoParams params;
  double near_m = 0, far_m = 0;  // 0: the mission's own depth range
};

Expected<NamedStereoSettings> parse_stereo_settings(const std::string& name_or_spec);

// The simulated mission's matcher: its depth range runs from just under the
// highest cable (0.8 m) to just past the ground below the hover (altitude +
// 0.7 m), as mission/sim/sim_devices.cpp sets it, unless the settings
// replace it.
StereoParams mission_stereo_params(const StereoCalibration& calib, double altitude_m,
                                   const NamedStereoSettings& settings);

}  // namespace nadir
