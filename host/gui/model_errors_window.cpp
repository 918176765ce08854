// The Model errors window: the errors the model opened with, each settled
// by editing what it names or by accepting the value shown (a default).
#include "gui/app.h"
#include "gui/panels.h"

#include <imgui.h>

#include <algorithm>
#include <string>

namespace adit::gui {

void draw_model_errors_window(App& app) {
  if (!app.show_model_errors) return;
  if (app.model_errors.empty()) {
    app.show_model_errors = false;
    return;
  }
  const ImGuiViewport* screen = ImGui::GetMainViewport();
  const float font = ImGui::GetFontSize();
  // Top centre, clear of the axis triad (bottom left) and the colour bar (right).
  ImGui::SetNextWindowPos(
      ImVec2(screen->WorkPos.x + screen->WorkSize.x * 0.5f, screen->WorkPos.y + 10.0f),
      ImGuiCond_Appearing, ImVec2(0.5f, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(std::min(font * 40.0f, screen->WorkSize.x * 0.6f), 0.0f),
                           ImGuiCond_Appearing);
  if (!ImGui::Begin("Model errors", &app.show_model_errors, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return;
  }
  const std::size_t count = app.model_errors.entries().size();
  ImGui::TextWrapped(
      "The model opened with %zu error%s. Each value shown in its place is a default, "
      "not what the file holds. The analysis waits until every error is fixed (edit what it "
      "names) or its shown value is accepted.",
      count, count == 1 ? "" : "s");
  ImGui::Separator();
  std::size_t accepted = count;
  for (std::size_t i = 0; i < count; ++i) {
    ImGui::PushID(int(i));
    if (ImGui::SmallButton("Accept")) accepted = i;
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.40f, 1.0f), "%s",
                       app.model_errors.entries()[i].text.c_str());
    ImGui::PopID();
  }
  if (accepted < count) {
    app.log.info("accepted the value shown for: " + app.model_errors.entries()[accepted].text);
    app.model_errors.accept(accepted);
  }
  ImGui::End();
}

}  // namespace adit::gui
