// The document tree: entities grouped by kind; a click selects (the
// properties panel shows the selection), the context menu renames or
// deletes through undoable commands.
#include "gui/app.h"
#include "gui/panels.h"

#include "core/document/commands.h"

#include <imgui.h>

namespace adit::gui {
namespace {

struct KindGroup {
  core::EntityKind kind;
  const char* title;
};
constexpr KindGroup kGroups[] = {
    {core::EntityKind::Excavation, "Excavations"}, {core::EntityKind::SurfacePart, "Surface parts"},
    {core::EntityKind::PolylineSet, "Polyline sets"}, {core::EntityKind::Grid, "Grids"},
    {core::EntityKind::Dataset, "Datasets"},        {core::EntityKind::VisualLayer, "Visual layers"},
};

std::string summary(const core::Entity& entity) {
  if (const auto* e = std::get_if<core::ExcavationData>(&entity.data))
    return std::to_string(e->mesh.triangles.size()) + " triangles";
  if (const auto* p = std::get_if<core::PolylineSetData>(&entity.data))
    return std::to_string(p->polylines.size()) + " polylines";
  if (const auto* d = std::get_if<core::DatasetData>(&entity.data))
    return std::to_string(d->surfaces.size() + d->grids.size() + d->point_sets.size()) + " items";
  return {};
}

}  // namespace

void draw_document_tree(App& app) {
  const core::Document& document = app.document;
  const ImGuiTreeNodeFlags root_flags = ImGuiTreeNodeFlags_DefaultOpen | ImGuiTreeNodeFlags_SpanAvailWidth;
  const bool settings_selected = app.selected == core::kNoEntity;
  if (ImGui::Selectable("Model settings", settings_selected)) app.selected = core::kNoEntity;
  core::EntityId to_remove = core::kNoEntity;
  for (const KindGroup& group : kGroups) {
    const std::vector<core::EntityId> ids = document.ids(group.kind);
    if (ids.empty()) continue;
    const std::string title = std::string(group.title) + " (" + std::to_string(ids.size()) + ")";
    if (!ImGui::TreeNodeEx(group.title, root_flags, "%s", title.c_str())) continue;
    for (core::EntityId id : ids) {
      const core::Entity& entity = document.at(id);
      ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen |
                                 ImGuiTreeNodeFlags_SpanAvailWidth;
      if (app.selected == id) flags |= ImGuiTreeNodeFlags_Selected;
      ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<std::intptr_t>(id)), flags, "%s",
                        entity.name.c_str());
      if (ImGui::IsItemClicked()) app.selected = id;
      if (ImGui::BeginPopupContextItem()) {  // right click on the node
        app.selected = id;
        if (entity.kind() == core::EntityKind::Dataset &&
            !interpolable_fields(document, entity.name).empty() &&
            ImGui::MenuItem("Interpolate..."))
          open_interpolate_form(app.interpolate, document, entity.name);
        if (ImGui::MenuItem("Delete")) to_remove = id;
        ImGui::EndPopup();
      }
      const std::string info = summary(entity);
      if (!info.empty()) {
        ImGui::SameLine();
        ImGui::TextDisabled("%s", info.c_str());
      }
    }
    ImGui::TreePop();
  }
  if (to_remove != core::kNoEntity) {
    app.undo_stack.push(std::make_unique<core::RemoveEntityCommand>(to_remove));
    app.selected = core::kNoEntity;
  }
  if (document.size() == 0) ImGui::TextDisabled("(no entities)");
}

}  // namespace adit::gui
