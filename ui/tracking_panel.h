// TrackingPanel: the live nadir camera image, range and offsets, the
// centering command as an arrow, the detection rate, a plot of the offsets,
// and the robot's cell on a small terrain map.
#pragma once

#include <cstddef>

#include "mission/mission_model.h"
#include "ui/layout.h"
#include "ui/texture.h"

namespace nadir::ui {

class TrackingPanel {
 public:
  void draw(const MissionModel& model, const Rect& r);

 private:
  void draw_arrow(const TrackSampleRecord& s, float size);
  void draw_terrain_map(const MissionModel& m, float width);

  Texture frame_;
  const unsigned char* frame_data_ = nullptr;
  std::size_t frame_samples_ = 0;
};

}  // namespace nadir::ui
