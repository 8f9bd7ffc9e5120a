// The terrain map the site is chosen on and the robot is tracked over: both
// captures fused into the second one's camera frame (engine/analysis/
// fused_map.h), kept as a third CaptureOutcome so that everything that reads
// "the site's capture" (locating the robot, the site's world position, the
// views) reads it without knowing it is made of two.
#pragma once

#include <memory>

#include "engine/analysis/fused_map.h"
#include "mission/mission_model.h"

namespace nadir {

// The capture_index of the fused map (1 and 2 are the captures).
inline constexpr int kFusedCaptureIndex = 3;

// The level motion from `from`'s camera frame to `to`'s, through the world
// positions, yaws and altitudes of the poses the two were taken from.
LevelTransform capture_to_capture(const CaptureOutcome& from, const CaptureOutcome& to);

// Both captures in `second`'s frame, without the cables' own points, with
// the cables of both views (first's moved into second's frame) as its
// cable_grounds. nullptr when either capture has no cloud (an archive
// loaded without its blobs).
std::shared_ptr<const CaptureOutcome> fuse_captures(const CaptureOutcome& first,
                                                    const CaptureOutcome& second,
                                                    const AnalysisParams& params);

// `fused` with the cables of one more `view` (the coverage plan's extra
// capture) moved into its frame and added to its cable_grounds, so the site
// keeps clear of them. The terrain stays that of the two fused views.
std::shared_ptr<const CaptureOutcome> with_view_cables(const CaptureOutcome& fused,
                                                       const CaptureOutcome& view);

// The map the site is chosen on: the first two captures fused, with the
// extra view's cables when there is one (`extra` may be null).
std::shared_ptr<const CaptureOutcome> fuse_mission_captures(const CaptureOutcome& first,
                                                            const CaptureOutcome& second,
                                                            const CaptureOutcome* extra,
                                                            const AnalysisParams& params);

// What the archive's fused analysis record says it is made of.
const char* fused_map_label(bool with_extra_view);

}  // namespace nadir
