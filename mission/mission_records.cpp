// Names of the record kinds, as stored in the archive.
#include "mission/mission_records.h"

namespace nadir {

const char* event_kind_name(EventKind kind) {
  switch (kind) {
    case EventKind::Transition:
      return "transition";
    case EventKind::Alarm:
      return "alarm";
    case EventKind::Acknowledge:
      return "acknowledge";
    case EventKind::Decision:
      return "decision";
    case EventKind::Override:
      return "override";
    case EventKind::Note:
      return "note";
  }
  return "note";
}

}  // namespace nadir
