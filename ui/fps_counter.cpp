// Frames counted per half-second window.
#include "ui/fps_counter.h"

namespace nadir::ui {

void FpsCounter::frame(double now_s) {
  ++frames_;
  if (window_start_s_ < 0) {
    window_start_s_ = now_s;
    return;
  }
  ++window_frames_;
  const double elapsed = now_s - window_start_s_;
  if (elapsed >= 0.5) {
    fps_ = window_frames_ / elapsed;
    window_start_s_ = now_s;
    window_frames_ = 0;
  }
}

}  // namespace nadir::ui
