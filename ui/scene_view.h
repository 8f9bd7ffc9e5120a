// SceneView: the captures' reference images with the analysis overlay (one,
// the other, or both side by side), the hidden-cable finding where the cable
// was expected, the chosen site and the robot; the 3D view beside or instead.
#pragma once

#include "mission/mission_control.h"
#include "ui/cloud_view_3d.h"
#include "ui/layout.h"
#include "ui/texture.h"
#include "ui/view_settings.h"

namespace nadir::ui {

class SceneView {
 public:
  void draw(MissionControl& mission, const Rect& r, ViewSettings& settings);
  CloudView3D& cloud_view() { return cloud_view_; }

 private:
  void draw_capture(MissionControl& mission, const CaptureOutcome& capture, float width,
                    float height);

  struct OverlayImage {
    const CaptureOutcome* of = nullptr;
    Texture texture;
  };
  OverlayImage images_[3];  // views 1 and 2, the fused map
  CloudView3D cloud_view_;
};

}  // namespace nadir::ui
