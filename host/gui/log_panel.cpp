// The log: messages with their time, colour by level, newest at the
// bottom; above them the running job's progress bar with Cancel.
#include "gui/app.h"
#include "gui/panels.h"

#include <imgui.h>

namespace adit::gui {

void draw_log_panel(App& app) {
  if (app.worker.busy()) {
    const std::string stage = app.worker.stage();
    const std::string overlay = app.worker.label() + (stage.empty() ? "" : ": " + stage);
    ImGui::ProgressBar(app.worker.fraction(), ImVec2(-ImGui::GetFontSize() * 6.0f, 0), overlay.c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) app.worker.cancel();
  } else {
    ImGui::TextDisabled("Ready");
    ImGui::SameLine(ImGui::GetContentRegionAvail().x - ImGui::GetFontSize() * 3.0f);
    if (ImGui::SmallButton("Clear")) app.log.clear();
  }
  ImGui::Separator();
  ImGui::BeginChild("log lines", ImVec2(0, 0), false, ImGuiWindowFlags_HorizontalScrollbar);
  const std::vector<LogLine> lines = app.log.lines();
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(lines.size()));
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      const LogLine& line = lines[i];
      ImGui::TextDisabled("%s", line.time.c_str());
      ImGui::SameLine();
      const ImVec4 colour = line.level == LogLevel::Error     ? ImVec4(1.0f, 0.45f, 0.40f, 1.0f)
                            : line.level == LogLevel::Warning ? ImVec4(1.0f, 0.80f, 0.35f, 1.0f)
                                                              : ImVec4(0.86f, 0.88f, 0.90f, 1.0f);
      ImGui::TextColored(colour, "%s", line.text.c_str());
    }
  }
  // Follow new lines unless the user scrolled up.
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 1.0f) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
}

}  // namespace adit::gui
