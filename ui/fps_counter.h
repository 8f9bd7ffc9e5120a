// FpsCounter: frames per second measured over the last half second of frame
// times, for the status bar (the console must stay above 30 under Xvfb).
#pragma once

namespace nadir::ui {

class FpsCounter {
 public:
  // Call once per frame with a monotonic time in seconds.
  void frame(double now_s);
  double fps() const { return fps_; }
  long frames() const { return frames_; }

 private:
  double window_start_s_ = -1;
  int window_frames_ = 0;
  long frames_ = 0;
  double fps_ = 0;
};

}  // namespace nadir::ui
