// A real (or recorded) nadir camera feeding the mission's Track step.
#include "mission/camera/camera_track_source.h"

#include "engine/camera/image_folder_source.h"
#include "engine/camera/reconnecting_source.h"
#include "engine/camera/v4l2_camera.h"
#include "engine/common/stopwatch.h"
#include "mission/camera/track_observation.h"

namespace nadir {

CameraTrackSource::CameraTrackSource(std::unique_ptr<FrameSource> frames, RobotTracker tracker,
                                     CameraTrackOptions options)
    : frames_(std::move(frames)), tracker_(std::move(tracker)), options_(options) {}

Expected<TrackObservation> CameraTrackSource::observe(const VehicleState& vehicle) {
  const Stopwatch watch;
  auto frame = frames_->next_frame(options_.frame_timeout_s);
  if (!frame) return frame.error();
  if (!intrinsics_ || intrinsics_->width != frame->bgr.cols ||
      intrinsics_->height != frame->bgr.rows) {
    auto k = CameraIntrinsics::from_hfov(frame->bgr.cols, frame->bgr.rows, options_.hfov_deg);
    if (!k) return Error{frames_->name() + ": " + k.error().message};
    intrinsics_ = *k;
    tracker_.reset();
  }
  auto result = tracker_.track(frame->bgr, frame->timestamp_s);
  if (!result) return result.error();
  const VehiclePoseRecord& p = vehicle.pose;
  TrackObservation obs = observation_from_track(*result, *intrinsics_, options_.tag_size_m,
                                                {p.roll_deg, p.pitch_deg, p.yaw_deg}, centering_,
                                                frame->timestamp_s, frame->bgr.clone());
  obs.latency_ms = watch.elapsed_ms();
  return obs;
}

Expected<std::unique_ptr<TrackSource>> open_nadir_camera(const std::string& device_or_path,
                                                         const CameraTrackOptions& options) {
  std::unique_ptr<FrameSource> frames;
  if (device_or_path.rfind("/dev/", 0) == 0) {
    frames = std::make_unique<ReconnectingSource>(
        device_or_path, [device_or_path]() -> Expected<std::unique_ptr<FrameSource>> {
          auto camera = V4l2Camera::open(device_or_path);
          if (!camera) return camera.error();
          return std::unique_ptr<FrameSource>(std::move(*camera));
        });
  } else {
    ImageFolderOptions folder;
    folder.loop = true;
    auto source = ImageFolderSource::open(device_or_path, folder);
    if (!source) return source.error();
    frames = std::move(*source);
  }
  auto tracker = RobotTracker::create(RobotTrackerParams{});
  if (!tracker) return tracker.error();
  return std::unique_ptr<TrackSource>(
      std::make_unique<CameraTrackSource>(std::move(frames), std::move(*tracker), options));
}

}  // namespace nadir
