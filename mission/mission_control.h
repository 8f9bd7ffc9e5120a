// MissionControl: what the console needs of a mission: the model to draw and
// the operator's commands. A live Mission and a recorded mission being
// replayed both provide it, so the views are the same for operator and
// supervisor (a replay refuses every command: it is read-only).
#pragma once

#include <cstdint>
#include <string>

#include "engine/analysis/analysis_params.h"
#include "mission/mission_model.h"

namespace nadir {

class MissionControl {
 public:
  virtual ~MissionControl() = default;

  virtual const MissionModel& model() const = 0;
  virtual std::int64_t mission_id() const = 0;
  // False for a recorded mission: the commands below are refused (false).
  virtual bool live() const = 0;
  // The archive's last write error ("" when writes are fine).
  virtual std::string store_error() const = 0;

  // Operator commands; false when they do not apply now.
  virtual bool confirm() = 0;  // the primary action of the current step (Enter)
  virtual bool choose_cell(int row, int col) = 0;
  virtual bool override_site(const std::string& reason) = 0;
  virtual bool acknowledge(int alarm_id) = 0;
  virtual bool acknowledge_all() = 0;
  virtual bool abort(const std::string& reason) = 0;

  // Alarm shelving (ISA-18.2): out of the way for duration_s (at most the
  // mission's max_shelve_s), with a reason that is not blank; recorded.
  virtual bool shelve(int /*alarm_id*/, const std::string& /*reason*/, double /*duration_s*/) {
    return false;
  }
  virtual bool unshelve(int /*alarm_id*/) { return false; }
  // Finishing at Track. finish() refuses (and says why in the log) while
  // finish_concerns(model()) is not empty: the console shows those facts in
  // its confirmation, and finish_despite_concerns() records the decision
  // with them.
  virtual bool finish() { return false; }
  virtual bool finish_despite_concerns() { return false; }
  // The console is quit mid-mission: the mission is recorded as interrupted.
  virtual bool interrupt(const std::string& /*reason*/) { return false; }
  // The operator takes over from the search for a lost robot (the UAV holds).
  virtual bool take_over_search() { return false; }
  // At Choose site: fly over the selected cell (or, with none selected, the
  // refused place that came nearest) and survey again from there.
  virtual bool resurvey(const std::string& /*reason*/) { return false; }

  // Settings. The analysis parameters change only before the mission starts
  // (both captures must be analysed alike); the operator's name at any time.
  virtual const AnalysisParams& analysis_params() const = 0;
  virtual bool set_analysis_params(const AnalysisParams& params) = 0;
  virtual std::string operator_name() const = 0;
  virtual bool set_operator_name(const std::string& name) = 0;
};

}  // namespace nadir
