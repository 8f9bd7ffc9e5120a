// A capture and its analysis as the archive stores them (PNG images, a
// binary PLY cloud, the analysis parameters and summary) and back. The
// analysis is deterministic, so reading it back re-runs it with the stored
// parameters instead of storing every cell twice.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/common/expected.h"
#include "mission/fused_capture.h"
#include "mission/mission_model.h"

namespace nadir {

struct EncodedCapture {
  CaptureRecord capture;
  AnalysisRecord analysis;
};

// Off the frame loop: PNG and PLY encoding take tens of milliseconds.
EncodedCapture encode_capture(const CaptureOutcome& outcome, const AnalysisParams& params);

// The analysis summary alone (`source`: what the cloud came from), as
// encode_capture stores it; the fused map's is stored this way, its cloud
// being made again from the two captures.
AnalysisRecord encode_analysis(const CaptureOutcome& outcome, const AnalysisParams& params,
                               const std::string& source);

// A line in `problems` where the outcome's analysis and the stored summary
// (made by this version of the analysis) disagree.
void check_against_stored(const CaptureOutcome& outcome, const AnalysisRecord& stored,
                          std::vector<std::string>& problems);

// The outcome the operator saw, from its records. `analysis` may be null
// (the recorder died in between): it is then analysed with `fallback`.
// Where the stored summary and the re-analysis disagree, or a part cannot be
// decoded, a line naming the record goes to `problems`.
Expected<std::shared_ptr<const CaptureOutcome>> decode_capture(const CaptureRecord& capture,
                                                               const AnalysisRecord* analysis,
                                                               const AnalysisParams& fallback,
                                                               std::vector<std::string>& problems);

}  // namespace nadir
