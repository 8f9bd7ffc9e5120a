// Events of archives written before typed events (schema 2: the JSON of an
// event has no "v"), read into today's typed events. The old rows left some
// of the model implicit (the busy text, the rotation target, the cable
// comparison, the vehicle pose); this reader makes those events explicit, so
// old missions replay through the same reducer as new ones.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "mission/mission_events.h"
#include "mission/mission_model.h"

namespace nadir {

class LegacyEventReader {
 public:
  // The capture of this index stored last before the row being read (or null).
  using CaptureLookup = std::function<std::shared_ptr<const CaptureOutcome>(int capture_index)>;

  LegacyEventReader(double rotation_deg, CableMatchParams match)
      : rotation_deg_(rotation_deg), match_(match) {}

  // The typed events one old row stands for (none for a row it cannot read;
  // `problem` then says why).
  std::vector<MissionEvent> read(const EventRecord& row, const CaptureLookup& capture,
                                 std::string& problem);

 private:
  std::vector<MissionEvent> read_transition(const MissionEvent& base, const nlohmann::json& data);
  std::vector<MissionEvent> read_decision(const MissionEvent& base, const nlohmann::json& data);

  double rotation_deg_;
  CableMatchParams match_;
  std::shared_ptr<const CaptureOutcome> captures_[2];
};

// True when an events-table row predates typed events.
bool is_legacy_event(const EventRecord& row);

}  // namespace nadir
