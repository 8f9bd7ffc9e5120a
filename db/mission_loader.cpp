// Merging a mission's tables by sequence number into one stream of events.
#include "db/mission_loader.h"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "mission/capture_codec.h"
#include "mission/fused_capture.h"
#include "mission/legacy_events.h"
#include "mission/mission_config.h"

namespace nadir {
namespace {

// The mission's parameters as recorded in missions.config_json.
ev::MissionOpened opened_from_info(const MissionInfo& info, std::vector<std::string>& problems) {
  ev::MissionOpened o;
  o.operator_name = info.operator_name;
  const auto config = nlohmann::json::parse(info.config_json, nullptr, false);
  if (!config.is_object()) {
    problems.push_back("mission configuration is not JSON; using the defaults");
    return o;
  }
  if (config.contains("rotation_deg") && config["rotation_deg"].is_number())
    o.rotation_deg = config["rotation_deg"].get<double>();
  if (config.contains("analysis")) {
    if (auto params = analysis_params_from_json(config["analysis"], "mission configuration"))
      o.analysis = *params;
    else
      problems.push_back(params.error().message);
  }
  return o;
}

MissionEvent event_at(double t_s, MissionState state, EventPayload what) {
  MissionEvent e;
  e.t_s = t_s;
  e.state = state;
  e.what = std::move(what);
  return e;
}

ev::Telemetry telemetry_of(const TelemetryRecord& r) {
  ev::Telemetry t;
  t.vehicle.pose = r.pose;
  t.vehicle.commanded_yaw_deg = r.commanded_yaw_deg;
  t.vehicle.link_ok = r.link_ok;
  t.vehicle.robot_on_ground = r.robot_on_ground;
  t.vehicle.link.heartbeat_seen = r.heartbeat_age_s >= 0;
  t.vehicle.link.heartbeat_age_s = r.heartbeat_age_s;
  t.vehicle.link.message_rate_hz = r.message_rate_hz;
  t.vehicle.link.loss_percent = r.loss_percent;
  t.vehicle.link.guided = r.guided;
  t.vehicle.link.armed = r.armed;
  t.vehicle.link.mode = r.mode;
  return t;
}

// The rows of one mission in recording order, and the captures decoded once.
class Merger {
 public:
  explicit Merger(const ArchivedMission& m, RecordedMission& out)
      : m_(m),
        out_(out),
        opened_(opened_from_info(m.info, out.problems)),
        legacy_(opened_.rotation_deg, opened_.analysis.matching) {}

  void run() {
    struct Row {
      std::uint64_t seq;
      int table;  // 0 event, 1 capture, 2 track sample, 3 telemetry, 4 frame
      std::size_t index;
    };
    std::vector<Row> rows;
    for (std::size_t i = 0; i < m_.events.size(); ++i) rows.push_back({m_.events[i].seq, 0, i});
    for (std::size_t i = 0; i < m_.captures.size(); ++i)
      rows.push_back({seq(m_.capture_seqs, i), 1, i});
    for (std::size_t i = 0; i < m_.track_samples.size(); ++i)
      rows.push_back({seq(m_.track_sample_seqs, i), 2, i});
    for (std::size_t i = 0; i < m_.telemetry.size(); ++i)
      rows.push_back({seq(m_.telemetry_seqs, i), 3, i});
    for (std::size_t i = 0; i < m_.frames.size(); ++i)
      rows.push_back({seq(m_.frame_seqs, i), 4, i});
    std::stable_sort(rows.begin(), rows.end(),
                     [](const Row& a, const Row& b) { return a.seq < b.seq; });

    const bool has_opened = !m_.events.empty() && m_.events.front().event.kind == "mission_opened";
    if (!has_opened) push(event_at(0, MissionState::Idle, opened_));
    for (const Row& r : rows) {
      switch (r.table) {
        case 0:
          read_event(m_.events[r.index]);
          break;
        case 1:
          latest_capture_[m_.captures[r.index].capture_index] = r.index;
          break;
        case 2:
          push(event_at(m_.track_samples[r.index].t_s, state_,
                        ev::TrackSample{m_.track_samples[r.index], {}}));
          break;
        case 3:
          push(event_at(m_.telemetry[r.index].t_s, state_, telemetry_of(m_.telemetry[r.index])));
          break;
        case 4:
          read_frame(m_.frames[r.index]);
          break;
      }
    }
  }

 private:
  static std::uint64_t seq(const std::vector<std::uint64_t>& seqs, std::size_t i) {
    return i < seqs.size() ? seqs[i] : 0;
  }

  void push(MissionEvent e) {
    if (const auto* s = std::get_if<ev::StateChanged>(&e.what)) state_ = s->to;
    out_.events.push_back(std::move(e));
  }

  void read_frame(const FrameRecord& f) {
    if (f.jpeg.empty()) return;  // loaded without blobs
    push(event_at(f.t_s, state_,
                  ev::NadirFrame{std::make_shared<const std::vector<std::uint8_t>>(f.jpeg), {}}));
  }

  void read_event(const ArchivedEvent& row) {
    if (is_legacy_event(row.event)) {
      std::string problem;
      auto events = legacy_.read(
          row.event, [this](int index) { return capture_outcome(index, 0, 0); }, problem);
      if (!problem.empty()) out_.problems.push_back(problem);
      for (MissionEvent& e : events) push(std::move(e));
      return;
    }
    auto e = decode_event(row.event);
    if (!e) {
      out_.problems.push_back(e.error().message + " (seq " + std::to_string(row.seq) + ")");
      return;
    }
    if (auto* c = std::get_if<ev::CaptureAnalysed>(&e->what)) {
      c->outcome = capture_outcome(c->capture_index, c->capture_seq, c->analysis_seq);
      if (!c->outcome) out_.problems.push_back(e->text + ": its capture record cannot be read");
      if (c->capture_index == 1 || c->capture_index == 2)
        analysed_[c->capture_index - 1] = c->outcome;
      if (c->capture_index == kExtraCaptureIndex) analysed_extra_ = c->outcome;
    }
    if (std::holds_alternative<ev::ResurveyRequested>(e->what)) {
      analysed_extra_.reset();
      if (last_proposed_map_) earlier_survey_ = last_proposed_map_;  // as the reducer keeps it
    }
    if (auto* p = std::get_if<ev::SiteProposed>(&e->what); p && p->has_fused_map) {
      p->fused_map = fused_map(row.seq);
      last_proposed_map_ = p->fused_map;
    }
    push(std::move(*e));
  }

  // The map the site was proposed on (by the event at proposal_seq), fused
  // again from the captures as the live mission fused them (the loaded
  // captures have their clouds unless the archive was read without blobs:
  // then there is none to show), and checked against the map that survey
  // stored: the latest before the proposal (a re-survey stores another).
  std::shared_ptr<const CaptureOutcome> fused_map(std::uint64_t proposal_seq) {
    if (!analysed_[0] || !analysed_[1]) return nullptr;
    auto fused =
        fuse_mission_captures(*analysed_[0], *analysed_[1],
                              {analysed_extra_.get(), earlier_survey_.get()}, opened_.analysis);
    const AnalysisRecord* stored = nullptr;
    for (std::size_t a = 0; a < m_.analyses.size(); ++a)
      if (m_.analyses[a].capture_index == kFusedCaptureIndex &&
          seq(m_.analysis_seqs, a) < proposal_seq)
        stored = &m_.analyses[a];
    if (fused && stored) check_against_stored(*fused, *stored, out_.problems);
    return fused;
  }

  // The capture of this index (by its sequence number when known, else the
  // latest one seen), with its analysis record, decoded once.
  std::shared_ptr<const CaptureOutcome> capture_outcome(int index, std::uint64_t capture_seq,
                                                        std::uint64_t analysis_seq) {
    std::size_t k = SIZE_MAX;
    if (capture_seq) {
      for (std::size_t i = 0; i < m_.captures.size(); ++i)
        if (seq(m_.capture_seqs, i) == capture_seq) k = i;
    } else if (auto it = latest_capture_.find(index); it != latest_capture_.end()) {
      k = it->second;
    }
    if (k == SIZE_MAX) return nullptr;
    if (auto it = decoded_.find(k); it != decoded_.end()) return it->second;
    const AnalysisRecord* analysis = find_analysis(k, analysis_seq);
    auto outcome = decode_capture(m_.captures[k], analysis, opened_.analysis, out_.problems);
    if (!outcome) out_.problems.push_back(outcome.error().message);
    return decoded_[k] = outcome ? *outcome : nullptr;
  }

  // Its analysis: by sequence number, else the first of its index after it.
  const AnalysisRecord* find_analysis(std::size_t capture, std::uint64_t analysis_seq) const {
    const std::uint64_t after = seq(m_.capture_seqs, capture);
    for (std::size_t a = 0; a < m_.analyses.size(); ++a) {
      const std::uint64_t s = seq(m_.analysis_seqs, a);
      if (analysis_seq
              ? s == analysis_seq
              : m_.analyses[a].capture_index == m_.captures[capture].capture_index && s > after)
        return &m_.analyses[a];
    }
    return nullptr;
  }

  const ArchivedMission& m_;
  RecordedMission& out_;
  ev::MissionOpened opened_;
  std::shared_ptr<const CaptureOutcome> analysed_[2];     // the latest of each index read
  std::shared_ptr<const CaptureOutcome> analysed_extra_;  // the coverage plan's extra view
  // The map of the latest proposal, and of the survey before a re-survey.
  std::shared_ptr<const CaptureOutcome> last_proposed_map_, earlier_survey_;
  LegacyEventReader legacy_;
  MissionState state_ = MissionState::Idle;
  std::map<int, std::size_t> latest_capture_;  // capture index -> its latest record
  std::map<std::size_t, std::shared_ptr<const CaptureOutcome>> decoded_;
};

}  // namespace

RecordedMission recorded_mission(const ArchivedMission& m) {
  RecordedMission out;
  out.id = m.id;
  out.info = m.info;
  out.outcome = m.outcome;
  out.ended_utc = m.ended_utc;
  Merger(m, out).run();
  return out;
}

Expected<RecordedMission> load_recorded_mission(ArchiveReader& reader, std::int64_t mission_id) {
  auto archived = reader.load_mission(mission_id, /*with_blobs=*/true);
  if (!archived) return archived.error();
  return recorded_mission(*archived);
}

}  // namespace nadir
