// The report page: summary, timeline, captures, site, cables, track, alarms,
// overrides and events, each its own function.
#include "report/report_html.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>

#include "engine/common/string_printf.h"

namespace nadir {

std::string report_fmt(const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::string text = string_vprintf(format, args);
  va_end(args);
  return text;
}

namespace {

const auto& fmt = report_fmt;

std::string html(std::string_view text) {
  std::string out;
  for (const char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

const char* state_color(MissionState s) {
  switch (s) {
    case MissionState::Idle:
      return "#9e9e9e";
    case MissionState::Capture1:
      return "#64b5f6";
    case MissionState::Rotate:
    case MissionState::Rotate3:
    case MissionState::Reposition:
      return "#ba68c8";
    case MissionState::Capture2:
    case MissionState::Capture3:
      return "#1e88e5";
    case MissionState::ChooseSite:
      return "#ffb300";
    case MissionState::Lower:
      return "#a1887f";
    case MissionState::Track:
      return "#43a047";
    case MissionState::Done:
      return "#1b5e20";
    case MissionState::Aborted:
      return "#e53935";
  }
  return "#9e9e9e";
}

// Alarms take their severity's colour, as in the console.
const char* event_color(const MissionEvent& e) {
  if (const auto* a = std::get_if<ev::AlarmRaised>(&e.what)) {
    switch (a->severity) {
      case AlarmSeverity::Warning:
        return "#d32f2f";
      case AlarmSeverity::Caution:
        return "#f9a825";
      case AlarmSeverity::Advisory:
        return "#90a4ae";
    }
  }
  switch (event_category(e.what)) {
    case EventKind::Transition:
      return "#212121";
    case EventKind::Alarm:
      return "#d32f2f";
    case EventKind::Acknowledge:
      return "#2e7d32";
    case EventKind::Decision:
      return "#1565c0";
    case EventKind::Override:
      return "#ef6c00";
    case EventKind::Note:
      return "#9e9e9e";
  }
  return "#9e9e9e";
}

std::string legend_svg(double left) {
  struct Item {
    const char* color;
    const char* name;
  };
  const Item items[] = {{"#212121", "state"},    {"#d32f2f", "warning"},
                        {"#f9a825", "caution"},  {"#2e7d32", "acknowledged"},
                        {"#1565c0", "decision"}, {"#ef6c00", "override"},
                        {"#9e9e9e", "note"}};
  std::string svg;
  for (const Item& item : items) {
    svg += fmt(R"(<rect x="%.1f" y="102" width="10" height="10" fill="%s"/>)", left, item.color);
    svg += fmt(R"(<text x="%.1f" y="111">%s</text>)", left + 14, item.name);
    left += 115;
  }
  return svg;
}

// One coloured band per state, a tick per event (hover for its text), a
// time axis and the legend.
std::string timeline_svg(const ReplayTimeline& timeline) {
  const double left = 50, span = 820, duration = std::max(timeline.duration_s(), 1e-9);
  const auto x_of = [&](double t) { return left + span * t / duration; };
  std::string svg = R"(<svg xmlns="http://www.w3.org/2000/svg" width="900" height="130" )"
                    R"(font-family="sans-serif" font-size="11">)";
  for (const StateBand& b : timeline.state_bands()) {
    const double w = std::max(x_of(b.to_s) - x_of(b.from_s), 1.0);
    svg += fmt(R"(<rect x="%.2f" y="10" width="%.2f" height="34" fill="%s">)", x_of(b.from_s), w,
               state_color(b.state));
    svg += fmt("<title>%s: %.1f s to %.1f s</title></rect>", mission_state_name(b.state), b.from_s,
               b.to_s);
    if (w > 40)
      svg += fmt(R"(<text x="%.2f" y="31" fill="white">%s</text>)", x_of(b.from_s) + 3,
                 mission_state_name(b.state));
  }
  for (const MissionEvent& e : timeline.mission().events) {
    if (!is_logged(e.what)) continue;
    const double x = x_of(e.t_s);
    const bool alarm = std::holds_alternative<ev::AlarmRaised>(e.what);
    svg += fmt(R"(<line x1="%.2f" y1="48" x2="%.2f" y2="%d" stroke="%s" stroke-width="1.5">)", x, x,
               alarm ? 68 : 62, event_color(e));
    svg += "<title>" + html(fmt("%.1f s ", e.t_s) + event_kind_name(e.what) + ": " + e.text) +
           "</title></line>";
  }
  for (int i = 0; i <= 4; ++i) {
    const double t = duration * i / 4;
    svg += fmt(R"(<line x1="%.2f" y1="72" x2="%.2f" y2="76" stroke="#555"/>)", x_of(t), x_of(t));
    svg += fmt(R"(<text x="%.2f" y="88" text-anchor="middle">%.1f s</text>)", x_of(t), t);
  }
  return svg + legend_svg(left) + "</svg>";
}

struct Counts {
  std::size_t events = 0, captures = 0, track = 0, telemetry = 0, frames = 0;
};
Counts count_records(const RecordedMission& m) {
  Counts c;
  for (const MissionEvent& e : m.events) {
    c.events += is_logged(e.what);
    c.captures += std::holds_alternative<ev::CaptureAnalysed>(e.what);
    c.track += std::holds_alternative<ev::TrackSample>(e.what);
    c.telemetry += std::holds_alternative<ev::Telemetry>(e.what);
    c.frames += std::holds_alternative<ev::NadirFrame>(e.what);
  }
  return c;
}

std::string summary_section(const ReplayTimeline& timeline, const MissionModel& m) {
  const RecordedMission& a = timeline.mission();
  std::string h = "<table>";
  const auto row = [&](const char* key, const std::string& value) {
    h += std::string("<tr><th>") + key + "</th><td>" + html(value) + "</td></tr>";
  };
  const Counts n = count_records(a);
  row("Operator", a.info.operator_name);
  row("Scene", a.info.scene);
  row("Seed", std::to_string(a.info.seed));
  row("Started (UTC)", a.info.wall_time_utc);
  row("Ended (UTC)", a.ended_utc.empty() ? "-" : a.ended_utc);
  row("Outcome", a.outcome);
  row("Last state", mission_state_name(m.state));
  row("Duration", fmt("%.1f s of mission time", timeline.duration_s()));
  row("Records", fmt("%zu events, %zu captures, %zu track samples, %zu telemetry samples, %zu "
                     "frames",
                     n.events, n.captures, n.track, n.telemetry, n.frames));
  h += "</table>\n";
  if (!timeline.problems().empty()) {
    h += "<h2 class=\"warn\">Records that could not be replayed as recorded</h2><ul>";
    for (const std::string& d : timeline.problems()) h += "<li>" + html(d) + "</li>";
    h += "</ul>\n";
  }
  return h;
}

std::string captures_section(const MissionModel& m, const std::vector<std::string>& images) {
  std::string h = "<h2>Captures</h2>\n";
  for (int i = 1; i <= 2; ++i) {
    const CaptureOutcome* c = m.capture(i);
    h += "<h3>Capture " + std::to_string(i) + "</h3>";
    if (!c) {
      h += "<p>Not taken.</p>";
      continue;
    }
    const VehiclePoseRecord& p = c->capture.pose;
    h += fmt(
        "<p>At %.1f s; UAV at E %.2f, N %.2f m, altitude %.2f m, yaw %.1f&deg;; %zu points.</p>",
        c->t_s, p.east_m, p.north_m, p.altitude_m, p.yaw_deg, c->capture.cloud.points.size());
    for (const std::string& name : {fmt("capture%d_left.png", i), fmt("capture%d_overlay.png", i)})
      if (std::find(images.begin(), images.end(), name) != images.end())
        h += "<img src=\"" + name + "\" alt=\"" + name + "\">";
    h += "\n";
  }
  return h;
}

std::string site_section(const MissionModel& m) {
  std::string h = "<h2>Site</h2>\n";
  if (m.site.row < 0) return h + "<p>No site chosen.</p>\n";
  h += fmt("<p>Cell (%d, %d)%s, %s the largest traversable region", m.site.row, m.site.col,
           m.site.recommended ? ", recommended" : ", chosen by the operator",
           m.site.inside_largest_region ? "inside" : "<b class=\"warn\">outside</b>");
  if (m.site.recommended) h += fmt(", %.2f m clear", m.site.clearance_m);
  if (m.site.overridden) h += ", <b class=\"warn\">lowered by an override</b>";
  return h + ".</p>\n";
}

std::string cable_rows(const CaptureOutcome* c) {
  if (!c) return "<p>No capture.</p>";
  if (c->analysis.cables.cables.empty()) return "<p>No cable seen.</p>";
  std::string out = "<table><tr><th>#</th><th>class</th><th>orientation</th><th>votes</th></tr>";
  for (std::size_t i = 0; i < c->analysis.cables.cables.size(); ++i) {
    const Cable& cable = c->analysis.cables.cables[i];
    out += fmt("<tr><td>%zu</td><td>%s</td><td>%.1f&deg;</td><td>%d</td></tr>", i,
               cable.cls == CableClass::Primary ? "primary" : "secondary", cable.orientation_deg,
               cable.votes);
  }
  return out + "</table>";
}

std::string cables_section(const MissionModel& m) {
  std::string h = "<h2>Cables</h2>\n";
  for (int i = 1; i <= 2; ++i)
    h += "<h3>View " + std::to_string(i) + "</h3>" + cable_rows(m.capture(i));
  if (!m.cable_views)
    return h + "<p>The views were not compared (the mission did not reach the site choice).</p>\n";
  h += fmt("<p>Measured image rotation between the views: %.1f&deg;.</p>", m.measured_rotation_deg);
  h += "<table><tr><th>matched</th><th>view 1 #</th><th>view 2 #</th><th>error</th></tr>";
  for (const CableMatch& match : m.cable_views->matches)
    h += fmt("<tr><td>yes</td><td>%d</td><td>%d</td><td>%.1f&deg;</td></tr>", match.first_index,
             match.second_index, match.orientation_error_deg);
  h += "</table><table><tr><th>hidden in the other view</th><th>seen in view</th><th>#</th>"
       "<th>orientation</th><th>expected</th></tr>";
  for (const HiddenCable& hidden : m.cable_views->hidden)
    h += fmt(
        "<tr><td class=\"warn\">hidden</td><td>%d</td><td>%d</td><td>%.1f&deg;</td>"
        "<td>%.1f&deg;</td></tr>",
        hidden.view, hidden.cable_index, hidden.orientation_deg, hidden.expected_orientation_deg);
  return h + "</table>\n";
}

std::string track_section(const MissionModel& m, bool has_map) {
  std::size_t detected = 0;
  for (const TrackSampleRecord& s : m.track) detected += s.detected;
  std::string h =
      fmt("<h2>Track</h2>\n<p>%zu samples, %zu with the robot detected "
          "(<a href=\"track_samples.csv\">track_samples.csv</a>; the vehicle: "
          "<a href=\"telemetry.csv\">telemetry.csv</a>).</p>",
          m.track.size(), detected);
  if (has_map) h += "<img src=\"track_map.png\" alt=\"robot track over the terrain map\">";
  return h + "\n";
}

std::string alarms_section(const MissionModel& m) {
  std::string h = "<h2>Alarms</h2>\n";
  if (m.alarms.all().empty()) return h + "<p>None.</p>\n";
  h += "<table><tr><th>id</th><th>severity</th><th>alarm</th><th>raised</th><th>count</th>"
       "<th>acknowledged</th></tr>";
  for (const Alarm& al : m.alarms.all())
    h += "<tr><td>" + std::to_string(al.id) + "</td><td>" + alarm_severity_name(al.severity) +
         "</td><td>" + html(al.text) + "</td><td>" + fmt("%.1f s", al.raised_t_s) + "</td><td>" +
         std::to_string(al.count) + "</td><td>" +
         (al.acknowledged ? html(al.acknowledged_by) + fmt(" at %.1f s", al.acknowledged_t_s)
                          : std::string("<b class=\"warn\">open</b>")) +
         "</td></tr>";
  return h + "</table>\n";
}

std::string overrides_section(const RecordedMission& a) {
  std::string rows;
  for (const MissionEvent& e : a.events) {
    const auto* o = std::get_if<ev::SiteOverridden>(&e.what);
    if (!o) continue;
    std::string overridden;
    for (const std::string& item : o->overridden)
      overridden += (overridden.empty() ? "" : "; ") + item;
    rows += "<tr><td>" + fmt("%.1f s", e.t_s) + "</td><td>" + html(e.text) + "</td><td>" +
            html(overridden) + "</td></tr>";
  }
  return "<h2>Overrides</h2>\n" +
         (rows.empty()
              ? std::string("<p>None.</p>")
              : "<table><tr><th>time</th><th>override</th><th>checks overridden</th></tr>" + rows +
                    "</table>") +
         "\n";
}

std::string events_section(const RecordedMission& a) {
  std::string h =
      "<h2>Events</h2>\n<p><a href=\"events.csv\">events.csv</a></p><table><tr>"
      "<th>time</th><th>kind</th><th>state</th><th>what the operator was told</th></tr>";
  for (const MissionEvent& e : a.events)
    if (is_logged(e.what))
      h += "<tr><td>" + fmt("%.1f s", e.t_s) + "</td><td>" + event_kind_name(e.what) + "</td><td>" +
           mission_state_name(e.state) + "</td><td>" + html(e.text) + "</td></tr>";
  return h + "</table>\n";
}

}  // namespace

std::string report_index_html(const ReplayTimeline& timeline, const MissionModel& m,
                              const std::vector<std::string>& images) {
  const RecordedMission& a = timeline.mission();
  const bool has_map = std::find(images.begin(), images.end(), "track_map.png") != images.end();
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Mission " +
      std::to_string(a.id) + ": " + html(a.info.name) +
      "</title><style>body{font-family:sans-serif;margin:2em;max-width:1100px}"
      "table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:2px 8px;"
      "text-align:left;vertical-align:top}th{background:#eee}img{max-width:520px;margin:4px;"
      "border:1px solid #999}.warn{color:#b71c1c}</style></head><body>\n";
  h += "<h1>Mission " + std::to_string(a.id) + ": " + html(a.info.name) + "</h1>\n";
  h += summary_section(timeline, m);
  h += "<h2>Timeline</h2>\n" + timeline_svg(timeline) + "\n";
  h += captures_section(m, images) + site_section(m) + cables_section(m) +
       track_section(m, has_map) + alarms_section(m) + overrides_section(a) + events_section(a);
  return h + "</body></html>\n";
}

}  // namespace nadir
