// Mission: the guided mission as a state machine (transition table in
// mission_state.h). The operator's commands and the devices' reports move
// it. Everything that happens becomes a typed event (mission_events.h) that
// is stored at once and applied to the model with the same reducer replay
// uses, so the model the console draws is the model the archive rebuilds.
// It never blocks the caller: captures, analyses and tracking run as
// background work that update() collects.
#pragma once

#include <functional>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "mission/alarm_episodes.h"
#include "mission/clock.h"
#include "mission/mission_config.h"
#include "mission/mission_control.h"
#include "mission/mission_model.h"
#include "mission/mission_store.h"
#include "mission/recorded_mission.h"
#include "mission/robot_search.h"
#include "mission/site_checks.h"

namespace nadir {

struct MissionDevices {
  VehicleLink* vehicle = nullptr;
  StereoSource* stereo = nullptr;
  TrackSource* tracker = nullptr;  // may be null: the Track step then only waits for Finish
};

class Mission final : public MissionControl {
 public:
  // synchronous_work: run captures and tracking inline in update() (tests,
  // headless runs); otherwise on worker threads (the console).
  Mission(MissionDevices devices, MissionStore& store, const Clock& clock, MissionConfig config,
          bool synchronous_work);
  ~Mission() override;
  Mission(const Mission&) = delete;
  Mission& operator=(const Mission&) = delete;

  // Opens the mission in the store. Must be called once before anything else.
  Status open(MissionInfo info);

  // Operator commands. Each returns false (and says why in the log) when it
  // does not apply now.
  bool start();
  bool confirm() override;
  bool choose_cell(int row, int col) override;
  bool accept_site();
  bool override_site(const std::string& reason) override;
  bool acknowledge(int alarm_id) override;
  bool acknowledge_all() override;
  bool abort(const std::string& reason) override;
  const AnalysisParams& analysis_params() const override { return model_.analysis_params; }
  bool set_analysis_params(const AnalysisParams& params) override;
  std::string operator_name() const override { return model_.operator_name; }
  bool set_operator_name(const std::string& name) override;
  bool shelve(int alarm_id, const std::string& reason, double duration_s) override;
  bool unshelve(int alarm_id) override;
  bool finish() override;
  bool finish_despite_concerns() override;
  bool interrupt(const std::string& reason) override;
  bool take_over_search() override;
  bool resurvey(const std::string& reason) override;

  // Steps the vehicle, records its telemetry, collects finished work, checks
  // timeouts.
  void update();

  const MissionModel& model() const override { return model_; }
  const MissionConfig& config() const { return config_; }
  std::int64_t mission_id() const override { return mission_id_; }
  bool live() const override { return true; }
  std::string store_error() const override { return store_.last_error(); }
  MissionStore& store() { return store_; }

  // Called after each event is applied to the model (tests compare the live
  // model with the one the archive rebuilds).
  using EventObserver = std::function<void(const MissionEvent&, const MissionModel&)>;
  void set_event_observer(EventObserver observer) { observer_ = std::move(observer); }

  // Continues a mission recorded in the archive (after a crash) from its
  // last state: its events rebuild the model, work in progress is
  // restarted, the yaw re-commanded.
  Status resume(const RecordedMission& recorded);

 private:
  struct CaptureWork;
  struct TrackWork;

  // Records one event: stored, then applied to the model.
  void record(std::string text, EventPayload what);
  void persist(const MissionEvent& event);
  bool fire(Trigger trigger, const std::string& why);
  void enter(MissionState state);
  // Returns the alarm's id.
  int raise_alarm(const std::string& key, AlarmSeverity severity, const std::string& text,
                  bool blocks = false);
  // Clears the newest active alarm of the key, if any.
  void clear_alarm(const std::string& key, const std::string& why);
  void unshelve_expired();
  void watch_archive();
  // Aborts with `text` in the log (abort() is the operator's; the mission
  // stops itself when its archive fails).
  bool stop(const std::string& text, const std::string& reason);
  void finish_mission(std::vector<std::string> facts);
  double now_s() const;

  void record_telemetry_if_due();
  void record_link_events();
  bool hold_for_link(double dt_s);
  bool link_ready() const { return link_usable(vehicle_); }
  void start_capture(int index);
  void collect_capture();
  void command_rotation();
  void command_rotation_to(double target_yaw_deg);
  // After the second capture: true when the coverage plan sent the mission
  // to an extra view (Rotate3).
  bool plan_extra_capture();
  void update_rotate();
  void update_reposition();
  void start_lowering();
  void update_lower();
  void update_track();
  void collect_track();
  void on_captures_complete();
  void choose_recommended_site();
  bool select_site(int row, int col, ev::ChosenBy by);
  void record_track_sample(const TrackObservation& obs);
  void update_unsafe_episode();
  void on_robot_lost(double since_s);
  void on_robot_found();
  void act_on_search(const RobotSearch::Action& action);

  MissionDevices devices_;
  MissionStore& store_;
  const Clock& clock_;
  MissionConfig config_;
  bool synchronous_work_;
  std::int64_t mission_id_ = -1;
  double start_clock_s_ = 0;
  double last_update_s_ = 0;
  MissionModel model_;
  EventObserver observer_;

  // The vehicle as last read from the link (the model shows the recorded
  // telemetry; the mission's own decisions use the freshest reading).
  VehicleState vehicle_;
  double last_telemetry_s_ = -1e9;

  // Step bookkeeping.
  double state_entered_s_ = 0;
  double yaw_within_since_s_ = -1;
  bool yaw_timed_out_ = false;
  bool lower_timed_out_ = false;
  bool reposition_timed_out_ = false;
  double over_point_since_s_ = -1;  // hovering within tolerance of the re-survey point
  // Commands a step owes the vehicle, sent once the link takes them.
  bool yaw_commanded_ = false;
  bool move_commanded_ = false;
  int capture_pending_ = 0;  // a capture waiting for the link (its index)
  bool holding_ = false;     // the link is lost: the step waits
  double last_track_request_s_ = -1e9;
  double last_detection_s_ = 0;
  double last_frame_archived_s_ = -1e9;
  // The robot's last fix in the world frame (the search is centred there).
  bool last_fix_known_ = false;
  WorldPoint last_fix_;
  UnsafeMoveEpisodes unsafe_episodes_{config_.unsafe_move_clear_s};
  RobotSearch search_{config_};

  std::unique_ptr<CaptureWork> capture_work_;
  // The fused map of the latest second capture, until the site is proposed on it.
  std::shared_ptr<const CaptureOutcome> fused_map_;
  std::unique_ptr<TrackWork> track_work_;
};

}  // namespace nadir
