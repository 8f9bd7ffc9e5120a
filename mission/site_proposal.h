// The site the console proposes once both captures are in: the cables of the
// two views matched across the measured rotation, and the recommendation
// from both (cross_view_site.h). The live mission and the reader of old
// archives make the same proposal from the same captures.
#pragma once

#include "mission/mission_events.h"
#include "mission/mission_model.h"

namespace nadir {

// `site`: what the site must offer (SiteParams::clearance_only() for old
// archives, proposed before the footprint was judged). With a fused map
// (fused_capture.h) the site is recommended on it, clear of the cables of
// both views; without one (old archives) on view 2's grid.
ev::SiteProposed propose_site(const CaptureOutcome& first, const CaptureOutcome& second,
                              CableMatchParams match, const SiteParams& site,
                              std::shared_ptr<const CaptureOutcome> fused_map = nullptr);

}  // namespace nadir
