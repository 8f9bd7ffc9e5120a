// HoldButton: a risky action confirmed by holding it, as QGroundControl's
// guided actions do: the mouse on the button, or the action's key, held for
// kHoldS seconds while a bar fills. A click or a tap of the key does nothing.
#pragma once

#include <imgui.h>

#include <string>

namespace nadir::ui {

// The key side of a hold: the key went down during this frame (an event
// from the frame loop) and whether it is down now.
struct HeldKey {
  bool pressed = false;
  bool down = false;
};

// How far a hold has got, without a window (unit-tested).
class HoldTimer {
 public:
  static constexpr double kHoldS = 1.0;
  // held: the button or its armed key is held at now_s. True once, on the
  // update the hold completes; a new hold needs a release first.
  bool update(bool held, double now_s);
  // 0 .. 1 of the hold.
  float progress(double now_s) const;

 private:
  double since_s_ = -1;
  bool fired_ = false;
};

class HoldButton {
 public:
  // Draws the button ("HOLD: <label>"); true on the frame the hold completes.
  // A key counts only when pressed while this button is shown: a key still
  // held from the previous step does not confirm the next one.
  bool draw(const char* id, const std::string& label, ImVec2 size, ImU32 color, bool enabled,
            HeldKey key = {});
  // Being held now (the views may say what the hold will do).
  bool holding() const { return holding_; }

 private:
  HoldTimer timer_;
  bool key_armed_ = false;
  bool holding_ = false;
};

}  // namespace nadir::ui
