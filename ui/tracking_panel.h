// TrackingPanel: the nadir camera image (live, or the archived JPEG at the
// replay's cursor), range and offsets ("--", greyed, with the age of the
// last fix when the tag is not seen), the centering command as an arrow,
// the detection rate, plots of the offsets that keep their place, and the
// robot's cell, path and course on a small terrain map with its legend.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mission/mission_model.h"
#include "ui/layout.h"
#include "ui/texture.h"

namespace nadir::ui {

class TrackingPanel {
 public:
  // With NADIR_TRACKING_TRACE set to a file, every change of the panel's
  // status, range and offsets is appended to it (tests read what it shows).
  TrackingPanel();
  void draw(const MissionModel& model, const Rect& r);

 private:
  void update_frame(const MissionModel& m);
  void draw_numbers(const MissionModel& m, float width);
  void draw_arrow(const TrackSampleRecord& s, float size);
  void draw_terrain_map(const MissionModel& m, float width, float height);
  void draw_unsafe_moves(const MissionModel& m);

  Texture frame_;
  const unsigned char* frame_data_ = nullptr;
  const std::vector<std::uint8_t>* frame_jpeg_ = nullptr;
  std::size_t frame_samples_ = 0;
  double frame_t_s_ = -1;
  std::string trace_path_, last_traced_;
};

}  // namespace nadir::ui
