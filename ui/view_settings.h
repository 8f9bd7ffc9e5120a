// What the operator chose to see (view mode, captures, 3D options, help):
// state kept outside the drawing code, changed by keys and view widgets.
#pragma once

#include "ui/cell_colors.h"

namespace nadir::ui {

enum class SceneMode { Image2D, Cloud3D, Both };  // keys 2, 3, 5
// Key V cycles. Map: the terrain map the site is chosen on (both views fused;
// the latest view in missions recorded before maps were fused).
enum class CapturesShown { Map, First, Second, Both };

struct ViewSettings {
  SceneMode mode = SceneMode::Image2D;
  CapturesShown captures = CapturesShown::Map;
  bool planes = true;                                    // B
  bool cables = true;                                    // P
  CellColoring coloring = CellColoring::Traversability;  // F1..F5
  bool help = false;
  bool alarm_history = false;  // the strip's acknowledged alarms expanded
};

}  // namespace nadir::ui
