// HelpOverlay: every key and mouse action of the console (? or H), drawn from
// the same table the keys are dispatched from.
#pragma once

namespace nadir::ui {

class HelpOverlay {
 public:
  // Draws when `open`; clears it when the operator closes the window.
  void draw(bool& open, float display_w, float display_h);
};

}  // namespace nadir::ui
