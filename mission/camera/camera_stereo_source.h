// CameraStereoSource: the capture steps with a real stereo rig (two V4L2
// cameras paired by timestamp, or folders of left/right frames), through the
// same stereo pipeline the simulator's pairs go through.
#pragma once

#include <memory>
#include <string>

#include "engine/camera/v4l2_stereo_source.h"
#include "engine/stereo/stereo_calibration.h"
#include "engine/stereo/stereo_pipeline.h"
#include "engine/stereo/stereo_settings.h"
#include "mission/devices.h"

namespace nadir {

struct CameraStereoOptions {
  // The depth range to match over (m): from just under the highest cable to
  // just past the ground below the hover.
  double min_depth_m = 0.8, max_depth_m = 3.2;
  double frame_timeout_s = 2.0;
  // The matcher's other settings (its disparity range follows the depths).
  StereoParams matcher;
};

// Options for a named settings spec (engine/stereo/stereo_settings.h): its
// matcher, and its near= / far= as the depth range when given.
CameraStereoOptions camera_stereo_options(const NamedStereoSettings& settings);

class CameraStereoSource : public StereoSource {
 public:
  CameraStereoSource(std::unique_ptr<V4l2StereoSource> frames, StereoCalibration calibration,
                     const CameraStereoOptions& options);
  ~CameraStereoSource() override;
  // The pose is the vehicle's as reported when the pair arrives.
  Expected<StereoCapture> capture(const VehicleState& vehicle) override;

 private:
  std::unique_ptr<V4l2StereoSource> frames_;
  StereoCalibration calibration_;
  std::unique_ptr<StereoPipeline> pipeline_;
  CameraStereoOptions options_;
};

// --stereo-calib FILE --left A --right B: "/dev/videoN" devices, or folders.
Expected<std::unique_ptr<StereoSource>> open_stereo_cameras(const std::string& calibration_path,
                                                            const std::string& left,
                                                            const std::string& right,
                                                            const CameraStereoOptions& options);

}  // namespace nadir
