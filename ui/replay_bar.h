// ReplayBar: the supervisor's timeline under the views — the mission's steps
// as coloured bands, events as ticks, a cursor to scrub, play/pause, speed,
// previous/next event, and the report export (run off the frame loop).
#pragma once

#include <imgui.h>

#include <future>
#include <string>

#include "replay/replay_player.h"
#include "ui/layout.h"

namespace nadir::ui {

class ReplayBar {
 public:
  static constexpr float kHeight = 112;

  // `archive_path` is read again by the export's own reader (the timeline
  // the views use is not shared with the worker thread).
  void draw(ReplayPlayer& player, const std::string& archive_path, const Rect& r);
  // The last export's outcome, "" before any ("Report: DIR/index.html").
  const std::string& export_status() const { return export_status_; }
  // True when the supervisor asked to go back to the mission list.
  bool back_requested() const { return back_requested_; }

 private:
  void draw_controls(ReplayPlayer& player, const std::string& archive_path);
  void draw_timeline(ReplayPlayer& player);
  void poll_export();

  std::string export_dir_ = "nadir-report";
  std::string export_status_;
  std::future<std::string> export_;
  bool back_requested_ = false;
};

// The colour of a state's band on the timeline.
ImU32 state_band_color(MissionState state);

}  // namespace nadir::ui
