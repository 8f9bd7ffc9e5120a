// Style, font and panel windows.
#include "ui/style.h"

#include <filesystem>

namespace nadir::ui {

ImU32 severity_color(AlarmSeverity s) {
  switch (s) {
    case AlarmSeverity::Warning:
      return kWarningRed;
    case AlarmSeverity::Caution:
      return kCautionAmber;
    case AlarmSeverity::Advisory:
      return kAdvisoryWhite;
  }
  return kAdvisoryWhite;
}

void apply_console_style(float font_size_px) {
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0;
  style.FrameRounding = 3;
  style.WindowBorderSize = 1;
  ImGuiIO& io = ImGui::GetIO();
  const char* dejavu = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  std::error_code ec;
  if (std::filesystem::exists(dejavu, ec)) io.Fonts->AddFontFromFileTTF(dejavu, font_size_px);
  if (io.Fonts->Fonts.empty()) io.Fonts->AddFontDefault();
}

bool begin_panel(const char* name, const Rect& r, ImGuiWindowFlags extra) {
  ImGui::SetNextWindowPos({r.x, r.y});
  ImGui::SetNextWindowSize({r.w, r.h});
  return ImGui::Begin(name, nullptr,
                      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                          ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                          ImGuiWindowFlags_NoBringToFrontOnFocus | extra);
}

}  // namespace nadir::ui
