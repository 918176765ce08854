// The Mesh check panel (summary of the last check and its defect rows; a
// click frames and highlights a defect), the Geometry menu's check items
// and View > Colour by quality.
#include "gui/app.h"
#include "gui/panels.h"

#include <imgui.h>

#include <algorithm>

namespace adit::gui {
namespace {

const ImVec4 kBad(1.0f, 0.45f, 0.40f, 1.0f), kGood(0.45f, 0.85f, 0.50f, 1.0f), kStale(1.0f, 0.75f, 0.30f, 1.0f);

bool can_reorient(const App& app) {
  const core::MeshCheckReport& r = app.mesh_check.report;
  return app.mesh_check.ran && (!r.misoriented_surfaces.empty() || r.inconsistent_edge_count > 0);
}

void count_row(const char* label, std::size_t count) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(label);
  ImGui::TableNextColumn();
  if (count)
    ImGui::TextColored(kBad, "%zu", count);
  else
    ImGui::TextDisabled("0");
}

void summary_table(const core::MeshCheckReport& r) {
  if (!ImGui::BeginTable("summary", 2, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg)) return;
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted("closed");
  ImGui::TableNextColumn();
  ImGui::TextColored(r.closed ? kGood : kBad, "%s", r.closed ? "yes" : "no");
  count_row("open edges", r.open_edge_count);
  count_row("non-manifold edges", r.nonmanifold_edge_count);
  count_row("inconsistently oriented edges", r.inconsistent_edge_count);
  count_row("misoriented surfaces", r.misoriented_surfaces.size());
  if (r.intersections_checked) {
    count_row("intersecting triangle pairs", r.intersecting_pair_count);
  } else {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted("intersections");
    ImGui::TableNextColumn();
    ImGui::TextDisabled("not checked");
  }
  count_row("degenerate triangles", r.degenerate_count);
  count_row("duplicate nodes", r.duplicate_count);
  count_row("NaN / Inf nodes", r.nonfinite_count);
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::Text("max aspect ratio (limit %.3g)", r.aspect_ratio_limit);
  ImGui::TableNextColumn();
  if (r.over_limit_count)
    ImGui::TextColored(kBad, "%.3g (%zu over)", r.max_aspect_ratio, r.over_limit_count);
  else
    ImGui::Text("%.3g", r.max_aspect_ratio);
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted("min angle");
  ImGui::TableNextColumn();
  ImGui::Text("%.3g deg", r.min_angle_deg);
  ImGui::EndTable();
}

void quality_combo(App& app) {
  const char* names[] = {"off", "aspect ratio", "min angle"};
  const std::optional<render::QualityMeasure> q = app.viewport.quality();
  int current = !q ? 0 : *q == render::QualityMeasure::AspectRatio ? 1 : 2;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
  if (ImGui::Combo("colour by quality", &current, names, 3))
    app.viewport.set_quality(current == 0   ? std::nullopt
                             : current == 1 ? std::optional(render::QualityMeasure::AspectRatio)
                                            : std::optional(render::QualityMeasure::MinAngle));
}

// Up and down step through the rows while the panel has the focus.
void step_with_keys(App& app) {
  const std::size_t count = app.mesh_check.defects.rows.size();
  if (count == 0 || !ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows)) return;
  const bool down = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_DownArrow));
  const bool up = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_UpArrow));
  if (!down && !up) return;
  const std::optional<std::size_t> at = app.mesh_check.selected;
  std::size_t next = 0;
  if (at) next = down ? std::min(*at + 1, count - 1) : (*at == 0 ? 0 : *at - 1);
  app.select_defect(next);
}

void defect_rows(App& app) {
  const core::DefectList& list = app.mesh_check.defects;
  step_with_keys(app);
  ImGui::BeginChild("defects", ImVec2(0, 0), true);
  std::size_t row = 0;
  for (const core::DefectGroup& g : list.groups) {
    ImGui::TextColored(kBad, "%s: %zu", core::defect_kind_name(g.kind), g.count);
    if (g.listed < g.count) {
      ImGui::SameLine();
      ImGui::TextDisabled("(first %zu listed)", g.listed);
    }
    for (std::size_t i = 0; i < g.listed; ++i, ++row) {
      const bool selected = app.mesh_check.selected == row;
      ImGui::PushID(int(row));
      if (ImGui::Selectable(list.rows[row].text.c_str(), selected)) {
        app.select_defect(row);
        app.mesh_check.scroll_to_selected = false;  // it is in sight: it was clicked
      }
      // A row chosen by the keys or from outside the panel comes into sight.
      if (selected && app.mesh_check.scroll_to_selected) {
        ImGui::SetScrollHereY(0.5f);
        app.mesh_check.scroll_to_selected = false;
      }
      ImGui::PopID();
    }
  }
  ImGui::EndChild();
}

}  // namespace

void draw_check_menu_items(App& app) {
  const bool busy = app.worker.busy();
  if (ImGui::MenuItem("Check meshes", "Ctrl+K", false, !busy)) app.run_mesh_check();
  if (ImGui::MenuItem("Reorient normals", nullptr, false, !busy && can_reorient(app))) app.reorient_normals();
  ImGui::MenuItem("Mesh check panel", nullptr, &app.mesh_check.panel_open);
}

void draw_quality_menu(App& app) {
  if (!ImGui::BeginMenu("Colour by quality")) return;
  const std::optional<render::QualityMeasure> q = app.viewport.quality();
  if (ImGui::MenuItem("Off", nullptr, !q)) app.viewport.set_quality(std::nullopt);
  if (ImGui::MenuItem("Aspect ratio", nullptr, q == render::QualityMeasure::AspectRatio))
    app.viewport.set_quality(render::QualityMeasure::AspectRatio);
  if (ImGui::MenuItem("Minimum angle", nullptr, q == render::QualityMeasure::MinAngle))
    app.viewport.set_quality(render::QualityMeasure::MinAngle);
  ImGui::EndMenu();
}

void draw_check_panel(App& app) {
  MeshCheckState& check = app.mesh_check;
  if (!check.panel_open) return;
  const ImGuiViewport* screen = ImGui::GetMainViewport();
  const float font = ImGui::GetFontSize();
  // Top left of the viewport, clear of the colour bar and the picked point.
  const float left = std::clamp(screen->WorkSize.x * 0.24f, 240.0f, 360.0f);
  ImGui::SetNextWindowPos(ImVec2(screen->WorkPos.x + left + 10.0f, screen->WorkPos.y + 10.0f), ImGuiCond_Appearing);
  // Narrow enough to leave the viewport's centre, where a framed defect is, clear.
  ImGui::SetNextWindowSize(ImVec2(font * 26.0f, std::min(font * 32.0f, screen->WorkSize.y * 0.62f)),
                           ImGuiCond_Appearing);
  ImGui::SetNextWindowBgAlpha(0.9f);
  if (!ImGui::Begin("Mesh check", &check.panel_open, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return;
  }
  const bool busy = app.worker.busy();
  if (!check.ran) {
    ImGui::TextWrapped("Checks every excavation mesh: closed, oriented into the rock, free of "
                       "intersections, well shaped.");
    ImGui::BeginDisabled(busy);
    if (ImGui::Button("Check meshes")) app.run_mesh_check();
    ImGui::EndDisabled();
    ImGui::End();
    return;
  }
  const core::MeshCheckReport& r = check.report;
  ImGui::Text("%zu surface%s, %zu nodes, %zu triangles", r.surface_count, r.surface_count == 1 ? "" : "s",
              r.node_count, r.triangle_count);
  if (check.stale) ImGui::TextColored(kStale, "Stale: an excavation changed since this check.");
  if (r.valid())
    ImGui::TextColored(kGood, "Valid: ready for the solver.");
  else
    ImGui::TextColored(kBad, "%zu defects found.", check.defects.total());
  summary_table(r);

  ImGui::BeginDisabled(busy);
  if (ImGui::Button(check.stale ? "Check again (stale)" : "Check again")) app.run_mesh_check();
  ImGui::SameLine();
  ImGui::BeginDisabled(!can_reorient(app));
  if (ImGui::Button("Reorient normals")) app.reorient_normals();
  ImGui::EndDisabled();
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Makes windings agree and normals point into the rock (one undo step).\n"
                      "A surface file's fix is written beside it (NAME-reoriented.obj) and read from there;\n"
                      "a mesh built from a recipe is fixed in the document only (the builder orients it itself).");
  quality_combo(app);
  ImGui::SameLine();
  bool xray = app.viewport.xray();
  if (ImGui::Checkbox("x-ray", &xray)) app.viewport.set_xray(xray);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Draw the meshes half transparent so highlights behind them show.");
  if (!check.defects.rows.empty()) {
    ImGui::Separator();
    ImGui::TextDisabled("Click a row (or step with up / down) to frame it.");
    defect_rows(app);
  }
  ImGui::End();
}

}  // namespace adit::gui
