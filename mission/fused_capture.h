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

// Captures whose cables the site must keep clear of besides the two fused
// views': the coverage plan's extra view, and the map of the survey before a
// re-survey (a cable it saw does not go away when the new views miss it).
// Either may be null.
struct OtherCables {
  const CaptureOutcome* extra_view = nullptr;
  const CaptureOutcome* earlier_survey = nullptr;
  bool empty() const { return !extra_view && !earlier_survey; }
};

// `fused` with the cables of `other` moved into its frame (and carried
// across its ground) and added to its cable_grounds. The terrain stays that
// of the two fused views.
std::shared_ptr<const CaptureOutcome> with_other_cables(const CaptureOutcome& fused,
                                                        const OtherCables& other);

// The map the site is chosen on: the first two captures fused, with the
// cables of `other`.
std::shared_ptr<const CaptureOutcome> fuse_mission_captures(const CaptureOutcome& first,
                                                            const CaptureOutcome& second,
                                                            const OtherCables& other,
                                                            const AnalysisParams& params);

// What the archive's fused analysis record says it is made of.
std::string fused_map_label(const OtherCables& other);

}  // namespace nadir
