// The archive's form of every event kind: its name, its class in the log and
// its JSON. Adding a kind means a struct in mission_events.h, a Kind<> line
// and a to_data/from_data pair here, and its case in mission_reducer.cpp.
#include "mission/mission_events.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <utility>

namespace nadir {
namespace {

using nlohmann::json;

// Thrown inside decoding only; decode_event turns it into an Error.
struct DecodeError {
  std::string message;
};

template <typename T>
T field(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) throw DecodeError{std::string("missing \"") + key + "\""};
  try {
    return it->get<T>();
  } catch (const json::exception&) {
    throw DecodeError{std::string("\"") + key + "\" has the wrong type"};
  }
}

template <typename T>
T field_or(const json& j, const char* key, T fallback) {
  return j.contains(key) ? field<T>(j, key) : fallback;
}

// JSON has no infinity: a clearance with nothing in reach is stored as null.
json distance_json(double d_m) { return std::isfinite(d_m) ? json(d_m) : json(nullptr); }
double distance_field(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it != j.end() && it->is_null()) return std::numeric_limits<double>::infinity();
  return field<double>(j, key);
}

MissionState state_field(const json& j, const char* key) {
  const auto s = mission_state_from_name(field<std::string>(j, key));
  if (!s) throw DecodeError{std::string("\"") + key + "\" is not a mission state"};
  return *s;
}

AnalysisParams analysis_field(const json& j, const char* key) {
  auto p = analysis_params_from_json(field<json>(j, key), key);
  if (!p) throw DecodeError{p.error().message};
  return *p;
}

AlarmSeverity severity_from_name(const std::string& name) {
  if (name == "warning") return AlarmSeverity::Warning;
  if (name == "advisory") return AlarmSeverity::Advisory;
  if (name == "caution") return AlarmSeverity::Caution;
  throw DecodeError{"unknown alarm severity \"" + name + "\""};
}

const char* decision_name(ev::Decision d) {
  switch (d) {
    case ev::Decision::Start:
      return "start";
    case ev::Decision::RetryCapture:
      return "retry_capture";
    case ev::Decision::RetryRotation:
      return "retry_rotation";
    case ev::Decision::ResumeLowering:
      return "resume_lowering";
    case ev::Decision::Finish:
      return "finish";
    case ev::Decision::Abort:
      return "abort";
    case ev::Decision::CloseInterrupted:
      return "close_interrupted";
    case ev::Decision::Interrupt:
      return "interrupt";
    case ev::Decision::TakeOverSearch:
      return "take_over_search";
    case ev::Decision::RetryMove:
      return "retry_move";
  }
  return "start";
}

ev::Decision decision_from_name(const std::string& name) {
  for (int d = 0; d <= int(ev::Decision::RetryMove); ++d)
    if (name == decision_name(ev::Decision(d))) return ev::Decision(d);
  throw DecodeError{"unknown decision \"" + name + "\""};
}

const char* lower_phase_name(ev::LowerPhase p) {
  switch (p) {
    case ev::LowerPhase::None:
      return "none";
    case ev::LowerPhase::MovingToSite:
      return "moving_to_site";
    case ev::LowerPhase::PayingOut:
      return "paying_out";
    case ev::LowerPhase::Paused:
      return "paused";
    case ev::LowerPhase::TouchedDown:
      return "touched_down";
  }
  return "none";
}

ev::LowerPhase lower_phase_from_name(const std::string& name) {
  for (int p = 0; p <= int(ev::LowerPhase::TouchedDown); ++p)
    if (name == lower_phase_name(ev::LowerPhase(p))) return ev::LowerPhase(p);
  throw DecodeError{"unknown lowering phase \"" + name + "\""};
}

const char* search_phase_name(ev::SearchPhase p) {
  switch (p) {
    case ev::SearchPhase::None:
      return "none";
    case ev::SearchPhase::Holding:
      return "holding";
    case ev::SearchPhase::Leg:
      return "leg";
    case ev::SearchPhase::Exhausted:
      return "exhausted";
    case ev::SearchPhase::Ended:
      return "ended";
  }
  return "none";
}

ev::SearchPhase search_phase_from_name(const std::string& name) {
  for (int p = 0; p <= int(ev::SearchPhase::Ended); ++p)
    if (name == search_phase_name(ev::SearchPhase(p))) return ev::SearchPhase(p);
  throw DecodeError{"unknown search phase \"" + name + "\""};
}

// --- Each kind: name, class, and its data -------------------------------------

template <typename T>
struct Kind;
#define NADIR_EVENT_KIND(Type, Name, Category)                 \
  template <>                                                  \
  struct Kind<ev::Type> {                                      \
    static constexpr const char* name = Name;                  \
    static constexpr EventKind category = EventKind::Category; \
  }
NADIR_EVENT_KIND(MissionOpened, "mission_opened", Transition);
NADIR_EVENT_KIND(StateChanged, "state_changed", Transition);
NADIR_EVENT_KIND(CaptureStarted, "capture_started", Note);
NADIR_EVENT_KIND(CaptureFailed, "capture_failed", Note);
NADIR_EVENT_KIND(CaptureAnalysed, "capture_analysed", Note);
NADIR_EVENT_KIND(RotationCommanded, "rotation_commanded", Note);
NADIR_EVENT_KIND(CoveragePlanned, "coverage_planned", Note);
NADIR_EVENT_KIND(SiteProposed, "site_proposed", Note);
NADIR_EVENT_KIND(ResurveyRequested, "resurvey_requested", Decision);
NADIR_EVENT_KIND(SiteChosen, "site_chosen", Decision);
NADIR_EVENT_KIND(SiteRefused, "site_refused", Note);
NADIR_EVENT_KIND(SiteAccepted, "site_accepted", Decision);
NADIR_EVENT_KIND(SiteOverridden, "site_overridden", Override);
NADIR_EVENT_KIND(LowerProgress, "lower_progress", Note);
NADIR_EVENT_KIND(AlarmRaised, "alarm_raised", Alarm);
NADIR_EVENT_KIND(AlarmAcknowledged, "alarm_acknowledged", Acknowledge);
NADIR_EVENT_KIND(AlarmCleared, "alarm_cleared", Note);
NADIR_EVENT_KIND(AlarmShelved, "alarm_shelved", Decision);
NADIR_EVENT_KIND(AlarmUnshelved, "alarm_unshelved", Note);
NADIR_EVENT_KIND(OperatorDecision, "operator_decision", Decision);
NADIR_EVENT_KIND(OperatorChanged, "operator_changed", Decision);
NADIR_EVENT_KIND(SettingsChanged, "settings_changed", Decision);
NADIR_EVENT_KIND(Telemetry, "telemetry", Note);
NADIR_EVENT_KIND(TrackSample, "track_sample", Note);
NADIR_EVENT_KIND(NadirFrame, "nadir_frame", Note);
NADIR_EVENT_KIND(TrackLost, "track_lost", Note);
NADIR_EVENT_KIND(TrackRegained, "track_regained", Note);
NADIR_EVENT_KIND(RobotSearch, "robot_search", Note);
NADIR_EVENT_KIND(LinkReport, "vehicle_link", Note);
NADIR_EVENT_KIND(MissionResumed, "mission_resumed", Note);
NADIR_EVENT_KIND(Note, "note", Note);
#undef NADIR_EVENT_KIND

template <typename T>
struct Tag {};

json to_data(const ev::MissionOpened& e) {
  return {{"operator", e.operator_name},
          {"analysis", analysis_params_to_json(e.analysis)},
          {"rotation_deg", e.rotation_deg}};
}
ev::MissionOpened from_data(const json& j, Tag<ev::MissionOpened>) {
  return {field<std::string>(j, "operator"), analysis_field(j, "analysis"),
          field<double>(j, "rotation_deg")};
}

json to_data(const ev::StateChanged& e) {
  return {{"from", mission_state_name(e.from)}, {"to", mission_state_name(e.to)}};
}
ev::StateChanged from_data(const json& j, Tag<ev::StateChanged>) {
  return {state_field(j, "from"), state_field(j, "to")};
}

json to_data(const ev::CaptureStarted& e) { return {{"capture_index", e.capture_index}}; }
ev::CaptureStarted from_data(const json& j, Tag<ev::CaptureStarted>) {
  return {field<int>(j, "capture_index")};
}

json to_data(const ev::CaptureFailed& e) {
  return {{"capture_index", e.capture_index}, {"reason", e.reason}};
}
ev::CaptureFailed from_data(const json& j, Tag<ev::CaptureFailed>) {
  return {field<int>(j, "capture_index"), field<std::string>(j, "reason")};
}

json to_data(const ev::CaptureAnalysed& e) {
  return {{"capture_index", e.capture_index},
          {"capture_seq", e.capture_seq},
          {"analysis_seq", e.analysis_seq}};
}
ev::CaptureAnalysed from_data(const json& j, Tag<ev::CaptureAnalysed>) {
  return {field<int>(j, "capture_index"), field<std::uint64_t>(j, "capture_seq"),
          field<std::uint64_t>(j, "analysis_seq"), nullptr};
}

json to_data(const ev::RotationCommanded& e) { return {{"target_yaw_deg", e.target_yaw_deg}}; }
ev::RotationCommanded from_data(const json& j, Tag<ev::RotationCommanded>) {
  return {field<double>(j, "target_yaw_deg")};
}

json to_data(const ev::CoveragePlanned& e) {
  json uncovered = json::array();
  for (const auto& [from, to] : e.uncovered_deg) uncovered.push_back({from, to});
  return {{"capture_yaws_deg", e.capture_yaws_deg},
          {"blind_half_width_deg", e.blind_half_width_deg},
          {"uncovered_deg", uncovered},
          {"extra_yaw_deg", e.extra_yaw_deg}};
}
ev::CoveragePlanned from_data(const json& j, Tag<ev::CoveragePlanned>) {
  ev::CoveragePlanned e;
  e.capture_yaws_deg = field<std::vector<double>>(j, "capture_yaws_deg");
  e.blind_half_width_deg = field<double>(j, "blind_half_width_deg");
  for (const auto& pair : field<std::vector<std::vector<double>>>(j, "uncovered_deg")) {
    if (pair.size() != 2) throw DecodeError{"\"uncovered_deg\": expected [from, to] pairs"};
    e.uncovered_deg.emplace_back(pair[0], pair[1]);
  }
  e.extra_yaw_deg = field<double>(j, "extra_yaw_deg");
  return e;
}

json to_data(const ev::ResurveyRequested& e) {
  return {{"east_m", e.east_m}, {"north_m", e.north_m}, {"row", e.row},
          {"col", e.col},       {"round", e.round},     {"reason", e.reason}};
}
ev::ResurveyRequested from_data(const json& j, Tag<ev::ResurveyRequested>) {
  return {field<double>(j, "east_m"), field<double>(j, "north_m"), field<int>(j, "row"),
          field<int>(j, "col"),       field<int>(j, "round"),      field<std::string>(j, "reason")};
}

json recommendation_json(const SiteRecommendation& r) {
  return {{"found", r.found},
          {"row", r.row},
          {"col", r.col},
          {"clearance_m", distance_json(r.clearance_m)},
          {"reason", r.reason},
          {"promising_row", r.promising_row},
          {"promising_col", r.promising_col}};
}
SiteRecommendation recommendation_from(const json& j) {
  SiteRecommendation r;
  r.found = field<bool>(j, "found");
  r.row = field<int>(j, "row");
  r.col = field<int>(j, "col");
  r.clearance_m = distance_field(j, "clearance_m");
  r.reason = field<std::string>(j, "reason");
  r.promising_row = field_or<int>(j, "promising_row", -1);  // missions before re-surveys
  r.promising_col = field_or<int>(j, "promising_col", -1);
  return r;
}

json to_data(const ev::SiteProposed& e) {
  json matches = json::array(), hidden = json::array();
  for (const CableMatch& m : e.cable_views.matches)
    matches.push_back({m.first_index, m.second_index, m.orientation_error_deg});
  for (const HiddenCable& h : e.cable_views.hidden)
    hidden.push_back({{"view", h.view},
                      {"cable_index", h.cable_index},
                      {"orientation_deg", h.orientation_deg},
                      {"expected_orientation_deg", h.expected_orientation_deg}});
  return {{"measured_rotation_deg", e.measured_rotation_deg},
          {"matches", matches},
          {"hidden", hidden},
          {"recommendation", recommendation_json(e.recommendation)},
          {"fused_map", e.has_fused_map}};
}
ev::SiteProposed from_data(const json& j, Tag<ev::SiteProposed>) {
  ev::SiteProposed e;
  e.measured_rotation_deg = field<double>(j, "measured_rotation_deg");
  for (const json& m : field<json>(j, "matches")) {
    if (!m.is_array() || m.size() != 3) throw DecodeError{"a cable match is not [a, b, error]"};
    e.cable_views.matches.push_back({m[0].get<int>(), m[1].get<int>(), m[2].get<double>()});
  }
  for (const json& h : field<json>(j, "hidden"))
    e.cable_views.hidden.push_back({field<int>(h, "view"), field<int>(h, "cable_index"),
                                    field<double>(h, "orientation_deg"),
                                    field<double>(h, "expected_orientation_deg")});
  e.recommendation = recommendation_from(field<json>(j, "recommendation"));
  e.has_fused_map = field_or<bool>(j, "fused_map", false);
  return e;
}

json to_data(const ev::SiteChosen& e) {
  return {{"row", e.row},
          {"col", e.col},
          {"by", e.by == ev::ChosenBy::Recommendation ? "recommendation" : "operator"},
          {"recommended", e.recommended},
          {"inside_largest_region", e.inside_largest_region},
          {"clearance_m", distance_json(e.clearance_m)},
          {"failures", e.failures},
          {"cable_m", distance_json(e.cable_m)},
          {"footprint_radius_m", e.footprint_radius_m},
          {"tilt_deg", e.tilt_deg},
          {"step_m", e.step_m}};
}
ev::SiteChosen from_data(const json& j, Tag<ev::SiteChosen>) {
  const std::string by = field<std::string>(j, "by");
  if (by != "recommendation" && by != "operator")
    throw DecodeError{"\"by\" is neither recommendation nor operator"};
  return {field<int>(j, "row"),
          field<int>(j, "col"),
          by == "recommendation" ? ev::ChosenBy::Recommendation : ev::ChosenBy::Operator,
          field<bool>(j, "recommended"),
          field<bool>(j, "inside_largest_region"),
          distance_field(j, "clearance_m"),
          field_or<std::vector<std::string>>(j, "failures", {}),
          j.contains("cable_m") ? distance_field(j, "cable_m") : 0.0,
          field_or<double>(j, "footprint_radius_m", 0),
          field_or<double>(j, "tilt_deg", 0),
          field_or<double>(j, "step_m", 0)};
}

json to_data(const ev::SiteRefused& e) { return {{"blockers", e.blockers}}; }
ev::SiteRefused from_data(const json& j, Tag<ev::SiteRefused>) {
  return {field<std::vector<std::string>>(j, "blockers")};
}

json to_data(const ev::SiteAccepted& e) { return {{"row", e.row}, {"col", e.col}}; }
ev::SiteAccepted from_data(const json& j, Tag<ev::SiteAccepted>) {
  return {field<int>(j, "row"), field<int>(j, "col")};
}

json to_data(const ev::SiteOverridden& e) {
  return {{"reason", e.reason}, {"overridden", e.overridden}, {"row", e.row}, {"col", e.col}};
}
ev::SiteOverridden from_data(const json& j, Tag<ev::SiteOverridden>) {
  return {field<std::string>(j, "reason"), field<std::vector<std::string>>(j, "overridden"),
          field<int>(j, "row"), field<int>(j, "col")};
}

json to_data(const ev::LowerProgress& e) {
  return {{"phase", lower_phase_name(e.phase)},
          {"site_east_m", e.site_east_m},
          {"site_north_m", e.site_north_m},
          {"distance_m", e.distance_m},
          {"tether_m", e.tether_m}};
}
ev::LowerProgress from_data(const json& j, Tag<ev::LowerProgress>) {
  return {lower_phase_from_name(field<std::string>(j, "phase")), field<double>(j, "site_east_m"),
          field<double>(j, "site_north_m"), field<double>(j, "distance_m"),
          field<double>(j, "tether_m")};
}

json to_data(const ev::AlarmRaised& e) {
  return {
      {"alarm_id", e.alarm_id}, {"key", e.key},       {"severity", alarm_severity_name(e.severity)},
      {"blocks", e.blocks},     {"repeat", e.repeat}, {"count", e.count}};
}
ev::AlarmRaised from_data(const json& j, Tag<ev::AlarmRaised>) {
  return {field<int>(j, "alarm_id"),
          field<std::string>(j, "key"),
          severity_from_name(field<std::string>(j, "severity")),
          field<bool>(j, "blocks"),
          field<bool>(j, "repeat"),
          field<int>(j, "count")};
}

json to_data(const ev::AlarmAcknowledged& e) { return {{"alarm_id", e.alarm_id}, {"by", e.by}}; }
ev::AlarmAcknowledged from_data(const json& j, Tag<ev::AlarmAcknowledged>) {
  return {field<int>(j, "alarm_id"), field<std::string>(j, "by")};
}

json to_data(const ev::AlarmCleared& e) { return {{"alarm_id", e.alarm_id}}; }
ev::AlarmCleared from_data(const json& j, Tag<ev::AlarmCleared>) {
  return {field<int>(j, "alarm_id")};
}

json to_data(const ev::AlarmShelved& e) {
  return {{"alarm_id", e.alarm_id}, {"by", e.by}, {"reason", e.reason}, {"until_t_s", e.until_t_s}};
}
ev::AlarmShelved from_data(const json& j, Tag<ev::AlarmShelved>) {
  return {field<int>(j, "alarm_id"), field<std::string>(j, "by"), field<std::string>(j, "reason"),
          field<double>(j, "until_t_s")};
}

json to_data(const ev::AlarmUnshelved& e) { return {{"alarm_id", e.alarm_id}}; }
ev::AlarmUnshelved from_data(const json& j, Tag<ev::AlarmUnshelved>) {
  return {field<int>(j, "alarm_id")};
}

json to_data(const ev::OperatorDecision& e) {
  json j = {{"decision", decision_name(e.decision)}, {"reason", e.reason}};
  if (!e.facts.empty()) j["facts"] = e.facts;
  return j;
}
ev::OperatorDecision from_data(const json& j, Tag<ev::OperatorDecision>) {
  return {decision_from_name(field<std::string>(j, "decision")),
          field_or<std::string>(j, "reason", ""),
          field_or<std::vector<std::string>>(j, "facts", {})};
}

json to_data(const ev::OperatorChanged& e) { return {{"from", e.from}, {"to", e.to}}; }
ev::OperatorChanged from_data(const json& j, Tag<ev::OperatorChanged>) {
  return {field<std::string>(j, "from"), field<std::string>(j, "to")};
}

json to_data(const ev::SettingsChanged& e) {
  return {{"analysis", analysis_params_to_json(e.analysis)}};
}
ev::SettingsChanged from_data(const json& j, Tag<ev::SettingsChanged>) {
  return {analysis_field(j, "analysis")};
}

json to_data(const ev::TrackLost& e) {
  json j = {{"since_s", e.since_s}};
  if (e.position_known) {
    j["east_m"] = e.east_m;
    j["north_m"] = e.north_m;
  }
  return j;
}
ev::TrackLost from_data(const json& j, Tag<ev::TrackLost>) {
  ev::TrackLost e{field<double>(j, "since_s")};
  e.position_known = j.contains("east_m");
  if (e.position_known) {
    e.east_m = field<double>(j, "east_m");
    e.north_m = field<double>(j, "north_m");
  }
  return e;
}

json to_data(const ev::RobotSearch& e) {
  return {{"phase", search_phase_name(e.phase)},
          {"leg", e.leg},
          {"legs", e.legs},
          {"centre_east_m", e.centre_east_m},
          {"centre_north_m", e.centre_north_m},
          {"target_east_m", e.target_east_m},
          {"target_north_m", e.target_north_m}};
}
ev::RobotSearch from_data(const json& j, Tag<ev::RobotSearch>) {
  return {search_phase_from_name(field<std::string>(j, "phase")),
          field<int>(j, "leg"),
          field<int>(j, "legs"),
          field<double>(j, "centre_east_m"),
          field<double>(j, "centre_north_m"),
          field<double>(j, "target_east_m"),
          field<double>(j, "target_north_m")};
}

json to_data(const ev::LinkReport& r) {
  const VehicleLinkEvent& e = r.event;
  json data = json::parse(e.data_json, nullptr, false);
  return {{"link_t_s", e.t_s},
          {"kind", link_event_kind_name(e.kind)},
          {"command", e.has_command ? json(vehicle_command_name(e.command)) : json(nullptr)},
          {"attempts", e.attempts},
          {"result", e.result},
          {"warning", e.warning},
          {"details", data.is_discarded() ? json::object() : data}};
}
ev::LinkReport from_data(const json& j, Tag<ev::LinkReport>) {
  VehicleLinkEvent e;
  e.t_s = field<double>(j, "link_t_s");
  const std::string kind = field<std::string>(j, "kind");
  bool known = false;
  for (int k = 0; k <= int(LinkEventKind::VehicleText); ++k)
    if (kind == link_event_kind_name(LinkEventKind(k))) {
      e.kind = LinkEventKind(k);
      known = true;
    }
  if (!known) throw DecodeError{"unknown link event \"" + kind + "\""};
  if (j.contains("command") && !j["command"].is_null()) {
    const std::string command = field<std::string>(j, "command");
    for (int c = 0; c <= int(VehicleCommand::Move); ++c)
      if (command == vehicle_command_name(VehicleCommand(c))) {
        e.has_command = true;
        e.command = VehicleCommand(c);
      }
    if (!e.has_command) throw DecodeError{"unknown vehicle command \"" + command + "\""};
  }
  e.attempts = field<int>(j, "attempts");
  e.result = field<std::string>(j, "result");
  e.warning = field<bool>(j, "warning");
  e.data_json = field_or<json>(j, "details", json::object()).dump();
  return {e};
}

json to_data(const ev::MissionResumed& e) { return {{"state", mission_state_name(e.state)}}; }
ev::MissionResumed from_data(const json& j, Tag<ev::MissionResumed>) {
  return {state_field(j, "state")};
}

json to_data(const ev::TrackRegained&) { return json::object(); }
ev::TrackRegained from_data(const json&, Tag<ev::TrackRegained>) { return {}; }
json to_data(const ev::Note&) { return json::object(); }
ev::Note from_data(const json&, Tag<ev::Note>) { return {}; }

// Telemetry, samples and frames have tables of their own (the store writes
// their rows); in the events table they would only be a marker.
json to_data(const ev::Telemetry&) { return json::object(); }
ev::Telemetry from_data(const json&, Tag<ev::Telemetry>) {
  throw DecodeError{"telemetry is stored in the telemetry table"};
}
json to_data(const ev::TrackSample&) { return json::object(); }
ev::TrackSample from_data(const json&, Tag<ev::TrackSample>) {
  throw DecodeError{"track samples are stored in the track_samples table"};
}
json to_data(const ev::NadirFrame&) { return json::object(); }
ev::NadirFrame from_data(const json&, Tag<ev::NadirFrame>) {
  throw DecodeError{"frames are stored in the frames table"};
}

// The payload of kind `name`, by trying each alternative of the variant.
template <std::size_t... I>
EventPayload payload_from(const std::string& name, const json& data, std::index_sequence<I...>) {
  std::optional<EventPayload> out;
  ((!out && name == Kind<std::variant_alternative_t<I, EventPayload>>::name
        ? (out = from_data(data, Tag<std::variant_alternative_t<I, EventPayload>>{}), true)
        : false),
   ...);
  if (!out) throw DecodeError{"unknown event kind \"" + name + "\""};
  return std::move(*out);
}

}  // namespace

const char* event_kind_name(const EventPayload& what) {
  return std::visit([](const auto& e) { return Kind<std::decay_t<decltype(e)>>::name; }, what);
}

EventKind event_category(const EventPayload& what) {
  return std::visit([](const auto& e) { return Kind<std::decay_t<decltype(e)>>::category; }, what);
}

bool is_logged(const EventPayload& what) {
  return !std::holds_alternative<ev::Telemetry>(what) &&
         !std::holds_alternative<ev::TrackSample>(what) &&
         !std::holds_alternative<ev::NadirFrame>(what);
}

EventRecord encode_event(const MissionEvent& e) {
  json data = std::visit([](const auto& payload) { return to_data(payload); }, e.what);
  data["v"] = kEventFormatVersion;
  return {e.t_s,
          e.wall_time_utc,
          event_kind_name(e.what),
          mission_state_name(e.state),
          e.text,
          data.dump(-1, ' ', false, json::error_handler_t::replace)};
}

Expected<MissionEvent> decode_event(const EventRecord& r) {
  const std::string where = "event \"" + r.kind + "\" at " + std::to_string(r.t_s) + " s";
  const json data = json::parse(r.data_json, nullptr, /*allow_exceptions=*/false);
  if (!data.is_object()) return Error{where + ": data is not a JSON object"};
  const auto state = mission_state_from_name(r.state);
  if (!state) return Error{where + ": unknown mission state \"" + r.state + "\""};
  try {
    const int version = field<int>(data, "v");
    if (version > kEventFormatVersion)
      return Error{where + ": event format " + std::to_string(version) +
                   " is newer than this build knows (" + std::to_string(kEventFormatVersion) + ")"};
    MissionEvent e;
    e.t_s = r.t_s;
    e.wall_time_utc = r.wall_time_utc;
    e.state = *state;
    e.text = r.text;
    e.what =
        payload_from(r.kind, data, std::make_index_sequence<std::variant_size_v<EventPayload>>{});
    return e;
  } catch (const DecodeError& error) {
    return Error{where + ": " + error.message};
  }
}

}  // namespace nadir
