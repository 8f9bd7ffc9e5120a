// Named matcher settings for the stereo experiments and benchmarks: "before"
// (the settings up to issue 16), "chosen" (the defaults now), or a spec such
// as "mode=3way;band=1;p2=32;speckle=100;block=5;uniq=10" (keys not given
// keep today's defaults).
#pragma once

#include <string>

#include "engine/common/expected.h"
#include "engine/stereo/stereo_pipeline.h"

namespace nadir {

struct NamedStereoSettings {
  std::string name, spec;  // spec: every setting spelled out, for the report
  StereoParams params;
};

Expected<NamedStereoSettings> parse_stereo_settings(const std::string& name_or_spec);

// The simulated mission's matcher: its depth range runs from just under the
// highest cable (0.8 m) to just past the ground below the hover (altitude +
// 0.7 m), as mission/sim/sim_devices.cpp sets it.
StereoParams mission_stereo_params(const StereoCalibration& calib, double altitude_m,
                                   const StereoParams& base);

}  // namespace nadir
