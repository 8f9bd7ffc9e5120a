// Old archive rows to typed events. Old rows were keyed on their text and on
// which JSON fields they happened to carry; this is the one place that still
// knows those shapes.
#include "mission/legacy_events.h"

#include <nlohmann/json.hpp>

#include "engine/common/angles.h"
#include "mission/alarm_keys.h"
#include "mission/site_proposal.h"

namespace nadir {
namespace {

using nlohmann::json;

template <typename T>
T value_or(const json& j, const char* key, T fallback) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return fallback;
  try {
    return it->get<T>();
  } catch (const json::exception&) {
    return fallback;
  }
}

AlarmSeverity severity_from_name(const std::string& name) {
  if (name == "warning") return AlarmSeverity::Warning;
  if (name == "advisory") return AlarmSeverity::Advisory;
  return AlarmSeverity::Caution;
}

MissionEvent with(const MissionEvent& base, EventPayload what, std::string text = "") {
  MissionEvent e = base;
  e.what = std::move(what);
  if (!text.empty()) e.text = std::move(text);
  return e;
}

ev::Telemetry telemetry_at(const CaptureOutcome& c, bool robot_on_ground) {
  ev::Telemetry t;
  t.vehicle.pose = c.capture.pose;
  t.vehicle.robot_on_ground = robot_on_ground;
  return t;
}

}  // namespace

bool is_legacy_event(const EventRecord& row) {
  const json data = json::parse(row.data_json, nullptr, false);
  return !data.is_object() || !data.contains("v");
}

std::vector<MissionEvent> LegacyEventReader::read(const EventRecord& row,
                                                  const CaptureLookup& capture,
                                                  std::string& problem) {
  const auto state = mission_state_from_name(row.state);
  if (!state) {
    problem =
        "event at " + std::to_string(row.t_s) + " s: unknown mission state \"" + row.state + "\"";
    return {};
  }
  json data = json::parse(row.data_json, nullptr, false);
  if (!data.is_object()) {
    problem = "event at " + std::to_string(row.t_s) + " s: data is not JSON; kept as a note";
    data = json::object();
  }
  MissionEvent base;
  base.t_s = row.t_s;
  base.wall_time_utc = row.wall_time_utc;
  base.state = *state;
  base.text = row.text;
  base.what = ev::Note{};

  if (row.kind == "transition") return read_transition(base, data);
  if (row.kind == "decision") return read_decision(base, data);
  if (row.kind == "alarm") {
    ev::AlarmRaised a{value_or<int>(data, "alarm_id", 0),
                      value_or<std::string>(data, "key", ""),
                      severity_from_name(value_or<std::string>(data, "severity", "caution")),
                      value_or<bool>(data, "blocks", false),
                      value_or<bool>(data, "repeat", false),
                      value_or<int>(data, "count", 1)};
    std::vector<MissionEvent> out;
    if (a.key == alarm_key::kCaptureFailed)
      out.push_back(
          with(base, ev::CaptureFailed{*state == MissionState::Capture2 ? 2 : 1, row.text}));
    out.push_back(with(base, a));
    return out;
  }
  if (row.kind == "acknowledge")
    return {with(base, ev::AlarmAcknowledged{value_or<int>(data, "alarm_id", 0),
                                             value_or<std::string>(data, "by", "")})};
  if (row.kind == "override")
    return {with(
        base, ev::SiteOverridden{value_or<std::string>(data, "reason", ""),
                                 value_or<std::vector<std::string>>(data, "overridden", {}),
                                 value_or<int>(data, "row", -1), value_or<int>(data, "col", -1)})};
  if (data.contains("capture_index")) {  // "Capture N analysed"
    const int index = value_or<int>(data, "capture_index", 0);
    if (index < 1 || index > 2) return {base};
    auto outcome = capture(index);
    if (!outcome) {
      problem = row.text + ": its capture record cannot be read";
      return {base};
    }
    captures_[index - 1] = outcome;
    return {with(base, ev::CaptureAnalysed{index, 0, 0, outcome}),
            with(base, telemetry_at(*outcome, false))};
  }
  return {base};
}

std::vector<MissionEvent> LegacyEventReader::read_transition(const MissionEvent& base,
                                                             const json& data) {
  const auto to = mission_state_from_name(value_or<std::string>(data, "to", ""));
  const auto from = mission_state_from_name(value_or<std::string>(data, "from", ""));
  if (!to || !from) return {base};  // "Mission opened": only a note now
  std::vector<MissionEvent> out = {with(base, ev::StateChanged{*from, *to})};
  for (MissionEvent& e : out) e.state = *to;
  MissionEvent after = out.front();
  switch (*to) {
    case MissionState::Capture1:
    case MissionState::Capture2:
      out.push_back(with(after, ev::CaptureStarted{*to == MissionState::Capture1 ? 1 : 2}));
      break;
    case MissionState::Rotate:
      if (captures_[0])
        out.push_back(with(after, ev::RotationCommanded{wrap_heading_deg(
                                      captures_[0]->capture.pose.yaw_deg + rotation_deg_)}));
      break;
    case MissionState::ChooseSite:
      if (captures_[0] && captures_[1])
        out.push_back(with(after, propose_site(*captures_[0], *captures_[1], match_,
                                               SiteParams::clearance_only())));
      break;
    case MissionState::Track:
      if (captures_[1]) out.push_back(with(after, telemetry_at(*captures_[1], true)));
      break;
    default:
      break;
  }
  return out;
}

std::vector<MissionEvent> LegacyEventReader::read_decision(const MissionEvent& base,
                                                           const json& data) {
  if (data.contains("inside_largest_region")) {
    ev::SiteChosen chosen;
    chosen.row = value_or<int>(data, "row", -1);
    chosen.col = value_or<int>(data, "col", -1);
    chosen.recommended = value_or<bool>(data, "recommended", false);
    chosen.inside_largest_region = value_or<bool>(data, "inside_largest_region", false);
    chosen.clearance_m = value_or<double>(data, "clearance_m", 0);
    return {with(base, chosen)};
  }
  if (data.contains("row"))
    return {with(base,
                 ev::SiteAccepted{value_or<int>(data, "row", -1), value_or<int>(data, "col", -1)})};
  if (data.contains("operator"))
    return {with(base, ev::OperatorChanged{"", value_or<std::string>(data, "operator", "")})};
  if (data.contains("analysis")) {
    auto params = analysis_params_from_json(data["analysis"], "settings");
    if (params) return {with(base, ev::SettingsChanged{*params})};
    return {base};
  }
  if (data.contains("outcome"))
    return {with(base, ev::OperatorDecision{ev::Decision::CloseInterrupted, ""})};
  if (data.contains("reason"))
    return {with(base, ev::OperatorDecision{ev::Decision::Abort,
                                            value_or<std::string>(data, "reason", "")})};
  switch (base.state) {
    case MissionState::Idle:
      return {with(base, ev::OperatorDecision{ev::Decision::Start, ""})};
    case MissionState::Capture1:
    case MissionState::Capture2: {
      const int index = base.state == MissionState::Capture1 ? 1 : 2;
      return {with(base, ev::OperatorDecision{ev::Decision::RetryCapture, ""}),
              with(base, ev::CaptureStarted{index})};
    }
    case MissionState::Rotate:
      return {with(base, ev::OperatorDecision{ev::Decision::RetryRotation, ""})};
    case MissionState::Track:
      return {with(base, ev::OperatorDecision{ev::Decision::Finish, ""})};
    default:
      return {base};
  }
}

}  // namespace nadir
