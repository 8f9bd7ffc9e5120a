// The mission state machine: entry actions per state, guards on the
// operator's commands, background work collected in update(). Every change
// of the model goes through record(): an event, stored and then applied.
#include "mission/mission.h"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <utility>

#include "engine/common/angles.h"
#include "engine/image/image_io.h"
#include "mission/alarm_keys.h"
#include "mission/capture_codec.h"
#include "mission/coverage_plan.h"
#include "mission/cross_view_site.h"
#include "mission/fused_capture.h"
#include "mission/mission_reducer.h"
#include "mission/robot_cell.h"
#include "mission/site_proposal.h"
#include "mission/text_format.h"

namespace nadir {
namespace {

template <typename T>
bool is_ready(std::future<T>& f) {
  if (!f.valid()) return false;
  const auto status = f.wait_for(std::chrono::seconds(0));
  return status != std::future_status::timeout;  // ready, or deferred (runs on get)
}

// A frame for the archive: scaled to at most max_width_px, as JPEG.
std::shared_ptr<const std::vector<std::uint8_t>> encode_frame(const cv::Mat& frame,
                                                              int max_width_px, int quality) {
  cv::Mat small = frame;
  if (frame.cols > max_width_px && max_width_px > 0)
    cv::resize(
        frame, small,
        cv::Size(max_width_px, int(std::lround(frame.rows * double(max_width_px) / frame.cols))), 0,
        0, cv::INTER_AREA);
  auto jpeg = encode_jpeg(small, quality);
  if (!jpeg) return nullptr;  // the sample is still recorded; only the picture is missing
  return std::make_shared<const std::vector<std::uint8_t>>(std::move(*jpeg));
}

// The capture a capture step takes.
int capture_index_of(MissionState state) {
  if (state == MissionState::Capture1) return 1;
  return state == MissionState::Capture2 ? 2 : kExtraCaptureIndex;
}

}  // namespace

// A capture with its analysis and the records to store, made off the frame loop.
struct Mission::CaptureWork {
  int index = 1;
  struct Result {
    std::shared_ptr<const CaptureOutcome> outcome;
    EncodedCapture records;
    std::shared_ptr<const CaptureOutcome> fused_map;  // the second capture's, with the first
    AnalysisRecord fused_record;
  };
  std::future<Expected<Result>> result;
};

// One tracking frame, and the archive's copy of it when one is due.
struct Mission::TrackWork {
  struct Result {
    Expected<TrackObservation> observation = Error{""};
    std::shared_ptr<const std::vector<std::uint8_t>> jpeg;  // null: no frame archived
  };
  std::future<Result> result;
};

Mission::Mission(MissionDevices devices, MissionStore& store, const Clock& clock,
                 MissionConfig config, bool synchronous_work)
    : devices_(devices),
      store_(store),
      clock_(clock),
      config_(std::move(config)),
      synchronous_work_(synchronous_work) {}

Mission::~Mission() {
  // Background work holds references to the devices: let it finish.
  if (capture_work_ && capture_work_->result.valid()) capture_work_->result.wait();
  if (track_work_ && track_work_->result.valid()) track_work_->result.wait();
}

Status Mission::open(MissionInfo info) {
  if (info.wall_time_utc.empty()) info.wall_time_utc = wall_time_utc_now();
  auto id = store_.begin_mission(info);
  if (!id) return id.error();
  mission_id_ = *id;
  start_clock_s_ = last_update_s_ = clock_.now_s();
  vehicle_ = devices_.vehicle->state();
  record("Mission opened; press Start when the UAV hovers over the area.",
         ev::MissionOpened{config_.operator_name, config_.analysis, config_.rotation_deg});
  record_telemetry_if_due();
  return Ok{};
}

double Mission::now_s() const { return clock_.now_s() - start_clock_s_; }

void Mission::record(std::string text, EventPayload what) {
  MissionEvent e;
  e.t_s = now_s();
  e.wall_time_utc = wall_time_utc_now();
  e.state = model_.state;
  e.text = std::move(text);
  e.what = std::move(what);
  if (const auto* s = std::get_if<ev::StateChanged>(&e.what)) e.state = s->to;
  persist(e);
  apply(model_, e);
  if (observer_) observer_(e, model_);
}

void Mission::persist(const MissionEvent& e) {
  if (const auto* t = std::get_if<ev::Telemetry>(&e.what))
    store_.record_telemetry(mission_id_, telemetry_record(e.t_s, t->vehicle));
  else if (const auto* s = std::get_if<ev::TrackSample>(&e.what))
    store_.record_track_sample(mission_id_, s->sample);
  else if (const auto* f = std::get_if<ev::NadirFrame>(&e.what))
    store_.record_frame(mission_id_, {e.t_s, f->jpeg ? *f->jpeg : std::vector<std::uint8_t>{}});
  else
    store_.record_event(mission_id_, encode_event(e));
}

bool Mission::fire(Trigger trigger, const std::string& why) {
  const auto to = next_state(model_.state, trigger);
  if (!to || model_.outcome == "interrupted") return false;
  record(why, ev::StateChanged{model_.state, *to});
  enter(*to);
  return true;
}

void Mission::enter(MissionState state) {
  state_entered_s_ = now_s();
  switch (state) {
    case MissionState::Capture1:
      start_capture(1);
      break;
    case MissionState::Capture2:
      start_capture(2);
      break;
    case MissionState::Capture3:
      start_capture(kExtraCaptureIndex);
      break;
    case MissionState::Rotate:
      command_rotation();
      break;
    case MissionState::Rotate3:
      command_rotation_to(model_.coverage ? model_.coverage->extra_yaw_deg : vehicle_.pose.yaw_deg);
      break;
    case MissionState::ChooseSite:
      on_captures_complete();
      break;
    case MissionState::Reposition:
      move_commanded_ = false;
      reposition_timed_out_ = false;
      over_point_since_s_ = -1;
      break;
    case MissionState::Lower:
      start_lowering();
      break;
    case MissionState::Track:
      last_detection_s_ = now_s();
      unsafe_episodes_.reset();
      last_fix_known_ = false;
      break;
    case MissionState::Done:
    case MissionState::Aborted:
      devices_.vehicle->command_lower(false);
      store_.end_mission(mission_id_, state == MissionState::Done ? "completed" : "aborted",
                         wall_time_utc_now());
      break;
    case MissionState::Idle:
      break;
  }
}

// --- Operator commands -------------------------------------------------------

bool Mission::start() {
  if (model_.state != MissionState::Idle) return false;
  record(model_.operator_name + " started the mission",
         ev::OperatorDecision{ev::Decision::Start, ""});
  return fire(Trigger::Start, "Capturing the terrain from the hover");
}

bool Mission::confirm() {
  switch (model_.state) {
    case MissionState::Idle:
      return start();
    case MissionState::Capture1:
    case MissionState::Capture2:
    case MissionState::Capture3:
      if (!model_.capture_failed) return false;
      record(model_.operator_name + " retried the capture",
             ev::OperatorDecision{ev::Decision::RetryCapture, ""});
      start_capture(capture_index_of(model_.state));
      return true;
    case MissionState::Rotate:
    case MissionState::Rotate3:
      if (!yaw_timed_out_) return false;
      record(model_.operator_name + " re-commanded the rotation",
             ev::OperatorDecision{ev::Decision::RetryRotation, ""});
      enter(model_.state);
      return true;
    case MissionState::Reposition:
      if (!reposition_timed_out_) return false;
      record(model_.operator_name + " re-commanded the move",
             ev::OperatorDecision{ev::Decision::RetryMove, ""});
      enter(model_.state);
      return true;
    case MissionState::ChooseSite:
      return accept_site();
    case MissionState::Lower: {
      if (model_.lower.phase != ev::LowerPhase::Paused || !link_ready()) return false;
      record(model_.operator_name + " resumed the lowering",
             ev::OperatorDecision{ev::Decision::ResumeLowering, ""});
      ev::LowerProgress resumed = model_.lower;
      resumed.phase = ev::LowerPhase::PayingOut;
      record("Paying out the tether again", resumed);
      devices_.vehicle->command_lower(true);
      return true;
    }
    case MissionState::Track:
      return finish();
    default:
      return false;
  }
}

bool Mission::choose_cell(int row, int col) {
  return select_site(row, col, ev::ChosenBy::Operator);
}

bool Mission::select_site(int row, int col, ev::ChosenBy by) {
  if (model_.state != MissionState::ChooseSite) return false;
  const CaptureOutcome* c = model_.site_capture();
  if (!c || row < 0 || col < 0 || row >= c->analysis.grid.rows || col >= c->analysis.grid.cols)
    return false;
  const auto& t = c->analysis.traversability;
  const std::size_t i = std::size_t(row * c->analysis.grid.cols + col);
  const int largest = t.largest_region >= 0 ? t.regions[std::size_t(t.largest_region)].id : -2;
  const SiteRecommendation& r = model_.recommended_site;
  ev::SiteChosen chosen;
  chosen.row = row;
  chosen.col = col;
  chosen.by = by;
  chosen.recommended = r.found && r.row == row && r.col == col;
  chosen.inside_largest_region = t.region_of_cell[i] == largest;
  const SiteAssessment a = assess_site_in(model_, model_.analysis_params.site, row, col);
  chosen.clearance_m = a.clearance_m();
  chosen.failures = a.failures;
  chosen.cable_m = a.hazard_m;
  chosen.footprint_radius_m = a.footprint_radius_m;
  chosen.tilt_deg = a.ground.tilt_deg;
  chosen.step_m = a.ground.step_m;
  const std::string cell = "cell (" + std::to_string(row) + ", " + std::to_string(col) + ")";
  record((by == ev::ChosenBy::Recommendation ? "Recommended site selected: " + cell
                                             : model_.operator_name + " chose " + cell) +
             (chosen.inside_largest_region || !model_.analysis_params.site.room_on_acceptable_cells
                  ? ""
                  : " outside the largest traversable region") +
             (a.safe() ? "" : " (unsafe: " + a.failures.front() + ")"),
         chosen);
  return true;
}

bool Mission::set_analysis_params(const AnalysisParams& params) {
  if (model_.state != MissionState::Idle) return false;
  config_.analysis = params;
  record(model_.operator_name + " changed the analysis parameters", ev::SettingsChanged{params});
  return true;
}

bool Mission::set_operator_name(const std::string& name) {
  if (name.empty() || name == model_.operator_name) return false;
  record(model_.operator_name + " handed over to " + name,
         ev::OperatorChanged{model_.operator_name, name});
  config_.operator_name = name;
  return true;
}

bool Mission::accept_site() {
  if (model_.state != MissionState::ChooseSite) return false;
  const auto blockers = site_blockers(model_);
  if (!blockers.empty()) {
    std::string text = "Cannot accept the site: ";
    for (std::size_t i = 0; i < blockers.size(); ++i) text += (i ? "; " : "") + blockers[i];
    record(text, ev::SiteRefused{blockers});
    return false;
  }
  record(model_.operator_name + " accepted the site",
         ev::SiteAccepted{model_.site.row, model_.site.col});
  return fire(Trigger::SiteAccepted, "Lowering the robot");
}

bool Mission::override_site(const std::string& reason) {
  const bool blank = reason.find_first_not_of(" \t\r\n") == std::string::npos;
  if (model_.state != MissionState::ChooseSite || blank || model_.site.row < 0) return false;
  const auto blockers = site_blockers(model_);
  if (blockers.empty()) return accept_site();
  record(model_.operator_name + " overrode: " + reason,
         ev::SiteOverridden{reason, blockers, model_.site.row, model_.site.col});
  return fire(Trigger::SiteOverridden, "Lowering the robot (override)");
}

bool Mission::resurvey(const std::string& reason) {
  const bool blank = reason.find_first_not_of(" \t\r\n") == std::string::npos;
  const CaptureOutcome* map = model_.site_capture();
  if (model_.state != MissionState::ChooseSite || blank || !map) return false;
  const SiteRecommendation& r = model_.recommended_site;
  const bool selected = model_.site.row >= 0;
  const int row = selected ? model_.site.row : r.promising_row;
  const int col = selected ? model_.site.col : r.promising_col;
  if (row < 0 || col < 0) return false;  // nothing on the map worth a closer look
  const WorldPoint at = cell_world_position(*map, row, col);
  const ev::ResurveyRequested request{at.east_m, at.north_m,           row,
                                      col,       model_.resurveys + 1, reason};
  const double distance_m =
      std::hypot(at.east_m - vehicle_.pose.east_m, at.north_m - vehicle_.pose.north_m);
  record(model_.operator_name +
             format(" asked for a re-survey %.2f m away, over cell (%.0f, %.0f)", distance_m, row,
                    col) +
             (selected ? "" : " (the refused place that came nearest)") + ": " + reason,
         request);
  clear_alarm(alarm_key::kNoSite, "re-surveying");
  return fire(Trigger::ResurveyRequested, "Flying to the re-survey point");
}

// Over the new point, held still for the settle time, before capturing:
// a capture taken while moving would be of another place than its pose says.
void Mission::update_reposition() {
  if (!model_.resurvey_target) return;
  const ev::ResurveyRequested& to = *model_.resurvey_target;
  if (!move_commanded_ && link_ready()) {
    devices_.vehicle->command_move_to(to.north_m, to.east_m);
    move_commanded_ = true;
  }
  const VehiclePoseRecord& p = vehicle_.pose;
  const bool over = move_commanded_ && std::hypot(to.east_m - p.east_m, to.north_m - p.north_m) <=
                                           config_.site_tolerance_m;
  if (!over) {
    over_point_since_s_ = -1;
  } else if (over_point_since_s_ < 0) {
    over_point_since_s_ = now_s();
  } else if (now_s() - over_point_since_s_ >= config_.yaw_settle_s) {
    fire(Trigger::PositionReached, "Over the re-survey point; capturing the terrain again");
    return;
  }
  if (!reposition_timed_out_ && now_s() - state_entered_s_ > config_.lower_timeout_s) {
    reposition_timed_out_ = true;
    raise_alarm(alarm_key::kRepositionTimeout, AlarmSeverity::Caution,
                format("Not over the re-survey point after %.0f s (Enter re-commands the move)",
                       config_.lower_timeout_s));
  }
}

bool Mission::abort(const std::string& reason) {
  return stop(model_.operator_name + " aborted the mission: " + reason, reason);
}

bool Mission::stop(const std::string& text, const std::string& reason) {
  if (is_terminal(model_.state) || model_.outcome == "interrupted") return false;
  record(text, ev::OperatorDecision{ev::Decision::Abort, reason});
  return fire(Trigger::Abort, "Mission aborted");
}

// --- Device side ---------------------------------------------------------------

void Mission::update() {
  const double now = clock_.now_s();
  const double dt = now - last_update_s_;
  last_update_s_ = now;
  if (dt > 0) devices_.vehicle->step(dt);
  vehicle_ = devices_.vehicle->state();
  model_.t_s = now_s();
  record_telemetry_if_due();
  record_link_events();
  unshelve_expired();
  watch_archive();
  if (model_.outcome == "interrupted") return;  // quit: nothing acts any more
  collect_capture();
  if (hold_for_link(dt)) return;
  if (capture_pending_) start_capture(std::exchange(capture_pending_, 0));
  switch (model_.state) {
    case MissionState::Rotate:
    case MissionState::Rotate3:
      update_rotate();
      break;
    case MissionState::Reposition:
      update_reposition();
      break;
    case MissionState::Lower:
      update_lower();
      break;
    case MissionState::Track:
      update_track();
      break;
    default:
      break;
  }
}

void Mission::record_telemetry_if_due() {
  if (now_s() - last_telemetry_s_ < config_.telemetry_period_s - 1e-9) return;
  last_telemetry_s_ = now_s();
  record("", ev::Telemetry{vehicle_});
}

void Mission::start_capture(int index) {
  if (!vehicle_.link_ok) {
    capture_pending_ = index;  // its pose would be stale: taken once the link is back
    return;
  }
  capture_work_ = std::make_unique<CaptureWork>();
  capture_work_->index = index;
  record("", ev::CaptureStarted{index});
  StereoSource* source = devices_.stereo;
  const VehicleState vehicle = vehicle_;
  const AnalysisParams params = model_.analysis_params;
  const double t_s = now_s();
  // The second capture is fused with the first on the worker too: the fused
  // map costs about another analysis.
  std::shared_ptr<const CaptureOutcome> first = index == 2 ? model_.captures[0] : nullptr;
  auto job = [source, vehicle, params, index, t_s, first]() -> Expected<CaptureWork::Result> {
    auto capture = source->capture(vehicle);
    if (!capture) return capture.error();
    auto outcome = std::make_shared<CaptureOutcome>();
    outcome->capture_index = index;
    outcome->t_s = t_s;
    outcome->capture = std::move(capture).value();
    outcome->analysis = analyze_cloud(outcome->capture.cloud, params);
    CaptureWork::Result r;
    r.records = encode_capture(*outcome, params);
    if (first) r.fused_map = fuse_captures(*first, *outcome, params);
    if (r.fused_map) r.fused_record = encode_analysis(*r.fused_map, params, fused_map_label({}));
    r.outcome = std::move(outcome);
    return r;
  };
  capture_work_->result =
      std::async(synchronous_work_ ? std::launch::deferred : std::launch::async, std::move(job));
}

void Mission::collect_capture() {
  if (!capture_work_ || !is_ready(capture_work_->result)) return;
  auto result = capture_work_->result.get();
  const int index = capture_work_->index;
  capture_work_.reset();
  if (!result) {
    const std::string why = "Capture " + std::to_string(index) +
                            " failed: " + result.error().message + " (press Enter to retry)";
    record(why, ev::CaptureFailed{index, result.error().message});
    raise_alarm(alarm_key::kCaptureFailed, AlarmSeverity::Caution, why);
    return;
  }
  if (index == 2) fused_map_ = result->fused_map;
  const std::uint64_t capture_seq = store_.record_capture(mission_id_, result->records.capture);
  const std::uint64_t analysis_seq = store_.record_analysis(mission_id_, result->records.analysis);
  if (result->fused_map) store_.record_analysis(mission_id_, result->fused_record);
  const std::size_t cables = result->outcome->analysis.cables.cables.size();
  record((index == kExtraCaptureIndex ? std::string("Extra capture")
                                      : "Capture " + std::to_string(index)) +
             " analysed: " + std::to_string(cables) + " cable(s) seen",
         ev::CaptureAnalysed{index, capture_seq, analysis_seq, result->outcome});
  if (index == 2 && plan_extra_capture()) return;
  fire(Trigger::CaptureAnalysed,
       index == 1 ? "Rotating the UAV for the second view" : "Choose the deployment site");
}

// The measured yaws of both captures against the detector's blind cone: when
// some cable orientation lies in both cones, say which and why, and turn
// for one more view (the operator cannot see what no view could).
bool Mission::plan_extra_capture() {
  const std::vector<double> yaws_deg = {model_.capture(1)->capture.pose.yaw_deg,
                                        model_.capture(2)->capture.pose.yaw_deg};
  const double cone_deg = config_.cable_blind_half_width_deg;
  const CoveragePlan plan = plan_coverage(yaws_deg, cone_deg);
  if (!plan.extra_yaw_deg) return false;
  ev::CoveragePlanned planned{yaws_deg, cone_deg, {}, *plan.extra_yaw_deg};
  for (const OrientationInterval& i : plan.uncovered)
    planned.uncovered_deg.emplace_back(i.from_deg, i.to_deg);
  std::string text =
      "Orientations " + describe_orientations(plan.uncovered) +
      format(
          " seen by no capture (yaws %.1f and %.1f deg, blind +-%.1f deg): an extra capture "
          "at yaw %.1f deg",
          yaws_deg[0], yaws_deg[1], cone_deg, *plan.extra_yaw_deg);
  if (!plan.uncovered_after_extra.empty())
    text += "; it still misses " + describe_orientations(plan.uncovered_after_extra);
  record(text, planned);
  return fire(Trigger::OrientationsUncovered, "Turning for the extra view");
}

void Mission::command_rotation() {
  command_rotation_to(wrap_heading_deg(vehicle_.pose.yaw_deg + config_.rotation_deg));
}

void Mission::command_rotation_to(double target) {
  record(format("Turning to yaw %.1f deg", target), ev::RotationCommanded{target});
  yaw_commanded_ = false;
  yaw_within_since_s_ = -1;
  yaw_timed_out_ = false;
}

void Mission::update_rotate() {
  if (!yaw_commanded_) {
    if (!link_ready()) return;  // the link says why (a refused or lost event)
    devices_.vehicle->command_yaw(model_.rotation_target_yaw_deg);
    yaw_commanded_ = true;
  }
  const double error =
      std::abs(wrap_heading_deg(vehicle_.pose.yaw_deg - model_.rotation_target_yaw_deg));
  if (error <= config_.yaw_tolerance_deg) {
    if (yaw_within_since_s_ < 0) yaw_within_since_s_ = now_s();
    if (now_s() - yaw_within_since_s_ >= config_.yaw_settle_s) {
      fire(Trigger::YawReached, model_.state == MissionState::Rotate3
                                    ? "Yaw reached; capturing the extra view"
                                    : "Yaw reached; capturing the second view");
      return;
    }
  } else {
    yaw_within_since_s_ = -1;
  }
  if (!yaw_timed_out_ && now_s() - state_entered_s_ > config_.yaw_timeout_s) {
    yaw_timed_out_ = true;
    raise_alarm(
        alarm_key::kYawTimeout, AlarmSeverity::Caution,
        format("Yaw not reached after %.0f s: at %.1f deg, commanded %.1f deg (Enter "
               "retries)",
               config_.yaw_timeout_s, vehicle_.pose.yaw_deg, model_.rotation_target_yaw_deg));
  }
}

void Mission::on_captures_complete() {
  // Fused on the capture worker; a mission resumed from its archive fuses
  // here. The extra view adds its cables only: moving them is cheap.
  const CaptureOutcome* extra = model_.capture(kExtraCaptureIndex);
  const OtherCables other{extra, model_.earlier_survey_map.get()};
  if (!fused_map_ || fused_map_->t_s != model_.capture(2)->t_s) {
    fused_map_ = fuse_mission_captures(*model_.capture(1), *model_.capture(2), other,
                                       model_.analysis_params);
    if (fused_map_)
      store_.record_analysis(mission_id_, encode_analysis(*fused_map_, model_.analysis_params,
                                                          fused_map_label(other)));
  } else if (!other.empty()) {
    fused_map_ = with_other_cables(*fused_map_, other);
    store_.record_analysis(
        mission_id_, encode_analysis(*fused_map_, model_.analysis_params, fused_map_label(other)));
  }
  const ev::SiteProposed proposal =
      propose_site(*model_.capture(1), *model_.capture(2), model_.analysis_params.matching,
                   model_.analysis_params.site, fused_map_);
  const SiteRecommendation& r = proposal.recommendation;
  const std::string extra_cables =
      extra ? " (clear also of the extra view's " +
                  std::to_string(extra->analysis.cable_grounds.size()) + " cable(s))"
            : "";
  record((r.found ? "Proposed site: cell (" + std::to_string(r.row) + ", " + std::to_string(r.col) +
                        ")" + format(", %.2f m clear", r.clearance_m)
                  : "No site proposed: " + r.reason) +
             extra_cables,
         proposal);
  for (const HiddenCable& h : proposal.cable_views.hidden)
    raise_alarm(alarm_key::with(alarm_key::kHiddenCable, h.view, h.cable_index),
                AlarmSeverity::Warning,
                format("Hidden cable: seen at %.0f deg in view %.0f only, not at the expected "
                       "%.0f deg in view ",
                       h.orientation_deg, h.view, h.expected_orientation_deg) +
                    std::to_string(h.view == 1 ? 2 : 1),
                true);
  choose_recommended_site();
}

void Mission::choose_recommended_site() {
  const SiteRecommendation& r = model_.recommended_site;
  if (r.found) {
    select_site(r.row, r.col, ev::ChosenBy::Recommendation);
  } else {
    raise_alarm(alarm_key::kNoSite, AlarmSeverity::Caution, "No safe site found: " + r.reason);
  }
}

// First over the site, then down: the robot lands where the operator chose.
void Mission::start_lowering() {
  lower_timed_out_ = false;
  const WorldPoint site =
      cell_world_position(*model_.site_capture(), model_.site.row, model_.site.col);
  const VehiclePoseRecord& p = vehicle_.pose;
  const double distance_m = std::hypot(site.east_m - p.east_m, site.north_m - p.north_m);
  record(format("Moving %.2f m to hover over the site", distance_m),
         ev::LowerProgress{ev::LowerPhase::MovingToSite, site.east_m, site.north_m, distance_m,
                           p.tether_m});
  move_commanded_ = false;
}

void Mission::update_lower() {
  const VehiclePoseRecord& p = vehicle_.pose;
  ev::LowerProgress progress = model_.lower;
  if (progress.phase == ev::LowerPhase::MovingToSite && !move_commanded_ && link_ready()) {
    devices_.vehicle->command_move_to(progress.site_north_m, progress.site_east_m);
    move_commanded_ = true;
  }
  if (progress.phase == ev::LowerPhase::MovingToSite && move_commanded_ && link_ready() &&
      std::hypot(progress.site_east_m - p.east_m, progress.site_north_m - p.north_m) <=
          config_.site_tolerance_m) {
    devices_.vehicle->command_lower(true);
    progress.phase = ev::LowerPhase::PayingOut;
    progress.tether_m = p.tether_m;
    record("Over the site; paying out the tether", progress);
  }
  if (vehicle_.robot_on_ground) {
    devices_.vehicle->command_lower(false);
    progress.phase = ev::LowerPhase::TouchedDown;
    progress.tether_m = p.tether_m;
    record("", ev::Telemetry{vehicle_});  // the touch-down as the operator sees it
    last_telemetry_s_ = now_s();
    record(format("Touch-down with %.2f m of tether", p.tether_m), progress);
    fire(Trigger::TouchDown,
         format("Touch-down with %.2f m of tether; tracking the robot", p.tether_m));
    return;
  }
  if (!lower_timed_out_ && now_s() - state_entered_s_ > config_.lower_timeout_s) {
    lower_timed_out_ = true;
    raise_alarm(alarm_key::kLowerTimeout, AlarmSeverity::Caution,
                "No touch-down after " + std::to_string(int(config_.lower_timeout_s)) + " s");
  }
}

// --- Tracking --------------------------------------------------------------------

void Mission::update_track() {
  collect_track();
  if (model_.robot_lost) act_on_search(search_.update(now_s(), vehicle_.pose, link_ready()));
  if (!devices_.tracker || track_work_) return;
  if (now_s() - last_track_request_s_ < config_.control_period_s) return;
  last_track_request_s_ = now_s();
  const bool archive_frame = now_s() - last_frame_archived_s_ >= config_.frame_archive_period_s;
  if (archive_frame) last_frame_archived_s_ = now_s();
  TrackSource* tracker = devices_.tracker;
  const VehicleState vehicle = vehicle_;
  const int width = config_.frame_archive_width_px, quality = config_.frame_jpeg_quality;
  track_work_ = std::make_unique<TrackWork>();
  track_work_->result =
      std::async(synchronous_work_ ? std::launch::deferred : std::launch::async,
                 [tracker, vehicle, archive_frame, width, quality] {
                   TrackWork::Result r;
                   r.observation = tracker->observe(vehicle);
                   if (archive_frame && r.observation && !r.observation->frame_bgr.empty())
                     r.jpeg = encode_frame(r.observation->frame_bgr, width, quality);
                   return r;
                 });
  if (synchronous_work_) collect_track();
}

void Mission::collect_track() {
  if (!track_work_ || !is_ready(track_work_->result)) return;
  TrackWork::Result result = track_work_->result.get();
  track_work_.reset();
  if (!result.observation) {
    raise_alarm(alarm_key::kCameraLost, AlarmSeverity::Caution,
                "Nadir camera lost: " + result.observation.error().message);
    return;
  }
  clear_alarm(alarm_key::kCameraLost, "Nadir camera back");
  const TrackObservation& obs = *result.observation;
  if (result.jpeg) record("", ev::NadirFrame{result.jpeg, obs.frame_bgr});
  record_track_sample(obs);
  // Keep the robot under the UAV. The command is relative, deadbanded and
  // rate-limited by the tracker. While the robot is lost the search flies
  // the UAV instead (mission_track.cpp).
  if (link_ready() && !model_.robot_lost && obs.detected)
    devices_.vehicle->command_centering(obs.command_north_m, obs.command_east_m);
}

Status Mission::resume(const RecordedMission& recorded) {
  mission_id_ = recorded.id;
  model_ = final_model(recorded);
  start_clock_s_ = clock_.now_s() - model_.t_s;
  last_update_s_ = clock_.now_s();
  vehicle_ = devices_.vehicle->state();
  config_.operator_name = model_.operator_name;
  config_.analysis = model_.analysis_params;
  record(
      std::string("Mission resumed after an interruption in ") + mission_state_name(model_.state),
      ev::MissionResumed{model_.state});
  record_telemetry_if_due();
  state_entered_s_ = now_s();
  if (model_.state == MissionState::Rotate || model_.state == MissionState::Rotate3) {
    // Same target as before the interruption, not another 45 degrees.
    yaw_commanded_ = false;
    yaw_within_since_s_ = -1;
    yaw_timed_out_ = false;
  } else if (model_.state == MissionState::ChooseSite) {
    // Interrupted between the second analysis and the proposal, or between
    // the proposal and the recommended choice: finish what the step began
    // (else the archived analyses' site is lost and the step has no site).
    bool proposed = false, chosen = false;
    for (const MissionEvent& e : model_.log) {
      proposed |= std::holds_alternative<ev::SiteProposed>(e.what);
      chosen |= std::holds_alternative<ev::SiteChosen>(e.what);
    }
    if (!proposed && model_.capture(1) && model_.capture(2))
      on_captures_complete();
    else if (proposed && !chosen)
      choose_recommended_site();
  } else if (!is_terminal(model_.state) && model_.state != MissionState::Idle) {
    enter(model_.state);  // restart the step's work
  }
  return Ok{};
}

}  // namespace nadir
