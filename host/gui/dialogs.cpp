// Modal popups: path entry for Open, Save As and Import (typed paths; the
// folder's matching files are listed to click), the unsaved-changes
// question and the crash-recovery offer.
#include "gui/app.h"
#include "gui/panels.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>

namespace adit::gui {
namespace {

const char* popup_name(Dialog dialog) {
  switch (dialog) {
    case Dialog::Open: return "Open model";
    case Dialog::SaveAs: return "Save model as";
    case Dialog::Import: return "Import file";
    case Dialog::SavePicture: return "Save picture";
    case Dialog::ExportResults: return "Export results";
    case Dialog::ConfirmDiscard: return "Unsaved changes";
    case Dialog::RestoreRecovery: return "Restore unsaved work?";
    case Dialog::ConfirmDefectiveSolve: return "Solve a defective mesh?";
    case Dialog::About: return "About Adit";
    case Dialog::None: break;
  }
  return "";
}

// Files in the folder of the typed path whose names start with what was
// typed after the last slash (at most 12), for clicking instead of typing.
std::vector<std::string> completions(const std::string& typed) {
  namespace fs = std::filesystem;
  std::vector<std::string> found;
  const fs::path path(typed.empty() ? "./" : typed);
  const fs::path folder = typed.empty() || typed.back() == '/' ? path : path.parent_path();
  const std::string prefix = typed.empty() || typed.back() == '/' ? "" : path.filename().string();
  std::error_code error;
  for (fs::directory_iterator it(folder.empty() ? "." : folder, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0 || name[0] == '.') continue;
    found.push_back((folder / name).string() + (it->is_directory(error) ? "/" : ""));
  }
  std::sort(found.begin(), found.end());
  if (found.size() > 12) found.resize(12);
  return found;
}

void path_dialog(App& app, const char* action) {
  ImGui::TextUnformatted("Path:");
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 32.0f);
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  bool accept = ImGui::InputText("##path", &app.dialog_path, ImGuiInputTextFlags_EnterReturnsTrue);
  for (const std::string& candidate : completions(app.dialog_path))
    if (ImGui::Selectable(candidate.c_str())) app.dialog_path = candidate;
  if (app.dialog == Dialog::SavePicture) {
    ImGui::Separator();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
    ImGui::InputInt("width", &app.picture_width, 0);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
    ImGui::InputInt("height (pixels; 0: the viewport's)", &app.picture_height, 0);
    app.picture_width = std::clamp(app.picture_width, 0, 16384);
    app.picture_height = std::clamp(app.picture_height, 0, 16384);
  }
  ImGui::Separator();
  accept |= ImGui::Button(action);
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel");
  if (accept && !app.dialog_path.empty()) {
    const std::string chosen = app.dialog_path;
    const Dialog dialog = app.dialog;
    app.dialog = Dialog::None;
    ImGui::CloseCurrentPopup();
    if (dialog == Dialog::Open) app.unless_unsaved([&app, chosen] { app.open(chosen); });
    if (dialog == Dialog::SaveAs) app.save_as(chosen);
    if (dialog == Dialog::Import) app.import(chosen);
    if (dialog == Dialog::SavePicture) app.save_picture(chosen, app.picture_width, app.picture_height);
    if (dialog == Dialog::ExportResults) {
      try {
        app.export_results(chosen);
      } catch (const std::exception& e) {
        app.log.error(e.what());
      }
    }
  } else if (cancel) {
    app.dialog = Dialog::None;
    ImGui::CloseCurrentPopup();
  }
}

void confirm_discard(App& app) {
  ImGui::TextUnformatted("The document has unsaved changes.");
  ImGui::Spacing();
  auto finish = [&app](bool run) {
    std::function<void()> action = std::move(app.pending_action);
    app.pending_action = nullptr;
    app.dialog = Dialog::None;
    ImGui::CloseCurrentPopup();
    if (run && action) action();
  };
  if (ImGui::Button("Save")) {
    if (app.path.empty()) {
      // Ask for a path first; the pending action is dropped (save, then retry).
      finish(false);
      app.save();
    } else {
      app.save();
      finish(!app.dirty());
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard changes")) finish(true);
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) finish(false);
}

// A solve refused by the mesh check: the defects, and a deliberate way on.
void confirm_defective_solve(App& app) {
  ImGui::TextUnformatted("The mesh is not fit to solve: the stresses would be wrong.");
  for (const std::string& line : app.refused_mesh_defects) ImGui::BulletText("%s", line.c_str());
  ImGui::TextUnformatted("Geometry > Check meshes shows each defect.");
  ImGui::Spacing();
  auto close = [&] {
    app.dialog = Dialog::None;
    ImGui::CloseCurrentPopup();
  };
  if (ImGui::Button("Check meshes")) {
    close();
    app.run_mesh_check();
  }
  ImGui::SameLine();
  if (ImGui::Button("Solve anyway")) {
    close();
    app.run_analysis(true);
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) close();
}

void restore_recovery(App& app) {
  if (!app.offered_recovery) {
    app.dialog = Dialog::None;
    ImGui::CloseCurrentPopup();
    return;
  }
  const std::string& source = app.offered_recovery->source;
  ImGui::TextUnformatted("Adit did not close normally last time.");
  ImGui::Text("Unsaved work%s%s was kept (%s).", source.empty() ? "" : " on ", source.c_str(),
              Recovery::age(*app.offered_recovery).c_str());
  ImGui::Spacing();
  if (ImGui::Button("Restore")) {
    app.dialog = Dialog::None;
    ImGui::CloseCurrentPopup();
    app.restore_offered_recovery();
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard")) {
    app.decline_offered_recovery();
    app.dialog = Dialog::None;
    ImGui::CloseCurrentPopup();
  }
}

}  // namespace

void draw_dialogs(App& app) {
  if (app.dialog == Dialog::None) return;
  const char* name = popup_name(app.dialog);
  if (!ImGui::IsPopupOpen(name)) ImGui::OpenPopup(name);
  const ImVec2 centre = ImGui::GetMainViewport()->GetCenter();
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(name, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  switch (app.dialog) {
    case Dialog::Open: path_dialog(app, "Open"); break;
    case Dialog::SaveAs: path_dialog(app, "Save"); break;
    case Dialog::Import: path_dialog(app, "Import"); break;
    case Dialog::SavePicture: path_dialog(app, "Save"); break;
    case Dialog::ExportResults: path_dialog(app, "Export"); break;
    case Dialog::ConfirmDiscard: confirm_discard(app); break;
    case Dialog::RestoreRecovery: restore_recovery(app); break;
    case Dialog::ConfirmDefectiveSolve: confirm_defective_solve(app); break;
    case Dialog::About:
      ImGui::TextUnformatted("Adit: 3D stress analysis of underground excavations.");
      if (ImGui::Button("Close")) {
        app.dialog = Dialog::None;
        ImGui::CloseCurrentPopup();
      }
      break;
    case Dialog::None: break;
  }
  ImGui::EndPopup();
}

}  // namespace adit::gui
