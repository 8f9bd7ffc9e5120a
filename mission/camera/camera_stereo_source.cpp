// Real stereo pairs into organised clouds for the mission.
#include "mission/camera/camera_stereo_source.h"

#include "engine/camera/image_folder_source.h"

namespace nadir {

CameraStereoSource::CameraStereoSource(std::unique_ptr<V4l2StereoSource> frames,
                                       StereoCalibration calibration,
                                       const CameraStereoOptions& options)
    : frames_(std::move(frames)),
      calibration_(std::move(calibration)),
      pipeline_(std::make_unique<StereoPipeline>(
          calibration_, stereo_params_for_depth_range(calibration_, options.min_depth_m,
                                                      options.max_depth_m, options.matcher))),
      options_(options) {}

CameraStereoSource::~CameraStereoSource() = default;

Expected<StereoCapture> CameraStereoSource::capture(const VehicleState& vehicle) {
  auto pair = frames_->next_pair(options_.frame_timeout_s);
  if (!pair) return pair.error();
  StereoTimings timings;
  auto cloud = pipeline_->compute(pair->left.bgr, pair->right.bgr, &timings);
  if (!cloud) return cloud.error();
  StereoCapture c;
  c.left_bgr = pair->left.bgr;
  c.right_bgr = pair->right.bgr;
  c.cloud = std::move(cloud).value();
  c.pose = vehicle.pose;
  c.reference_camera_right_m = -0.5 * calibration_.baseline_m();  // a rig centred on the vehicle
  c.stereo_ms = timings.total_ms;
  return c;
}

CameraStereoOptions camera_stereo_options(const NamedStereoSettings& settings) {
  CameraStereoOptions o;
  o.matcher = settings.params;
  if (settings.near_m > 0) o.min_depth_m = settings.near_m;
  if (settings.far_m > 0) o.max_depth_m = settings.far_m;
  return o;
}

Expected<std::unique_ptr<StereoSource>> open_stereo_cameras(const std::string& calibration_path,
                                                            const std::string& left,
                                                            const std::string& right,
                                                            const CameraStereoOptions& options) {
  auto calibration = load_stereo_calibration(calibration_path);
  if (!calibration) return calibration.error();
  std::unique_ptr<V4l2StereoSource> frames;
  if (left.rfind("/dev/", 0) == 0) {
    auto pair = V4l2StereoSource::open_pair(left, right);
    if (!pair) return pair.error();
    frames = std::move(*pair);
  } else {
    ImageFolderOptions folder;
    folder.loop = true;
    auto l = ImageFolderSource::open(left, folder);
    if (!l) return l.error();
    auto r = ImageFolderSource::open(right, folder);
    if (!r) return r.error();
    frames = V4l2StereoSource::pair(std::move(*l), std::move(*r));
  }
  return std::unique_ptr<StereoSource>(
      std::make_unique<CameraStereoSource>(std::move(frames), std::move(*calibration), options));
}

}  // namespace nadir
