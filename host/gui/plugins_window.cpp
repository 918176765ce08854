// Plugins > List: every library the registry found, loaded (with its
// components) or refused (with the reason).
#include "gui/app.h"
#include "gui/panels.h"

#include <imgui.h>

namespace adit::gui {

void draw_plugins_window(App& app, bool* open) {
  ImGui::SetNextWindowSize(ImVec2(620, 380), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Plugins", open)) {
    ImGui::End();
    return;
  }
  if (ImGui::Button("Rescan")) app.rescan_plugins();
  ImGui::SameLine();
  ImGui::TextDisabled("folders: %zu", app.registry.folders().size());
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    for (const std::string& folder : app.registry.folders()) ImGui::TextUnformatted(folder.c_str());
    ImGui::EndTooltip();
  }
  ImGui::Separator();
  if (app.registry.libraries().empty()) ImGui::TextDisabled("no plugin libraries found");
  for (const core::LibraryEntry& library : app.registry.libraries()) {
    ImGui::PushID(library.path.c_str());
    const ImVec4 colour = library.loaded ? ImVec4(0.5f, 0.85f, 0.5f, 1) : ImVec4(1.0f, 0.55f, 0.4f, 1);
    ImGui::TextColored(colour, "%s", library.loaded ? "loaded " : "refused");
    ImGui::SameLine();
    const std::string title = library.name.empty() ? library.path : library.name + "  " + library.version;
    if (ImGui::TreeNode("lib", "%s", title.c_str())) {
      ImGui::TextWrapped("file: %s", library.path.c_str());
      if (!library.id.empty()) ImGui::Text("id: %s, SDK %s, kinds: %s", library.id.c_str(),
                                           library.sdk_version.c_str(), library.kinds.c_str());
      if (!library.loaded) ImGui::TextWrapped("reason: %s", library.reason.c_str());
      for (const std::string& component : library.component_ids) ImGui::BulletText("%s", component.c_str());
      ImGui::TreePop();
    } else if (!library.loaded) {
      ImGui::SameLine();
      ImGui::TextDisabled("(%s)", library.reason.c_str());
    }
    ImGui::PopID();
  }
  ImGui::End();
}

}  // namespace adit::gui
