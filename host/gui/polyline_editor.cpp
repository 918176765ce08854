// The vertices of the selected polyline set in the properties panel: per
// polyline a closed toggle and a table of x, y, z (drag or type; each edit
// of a field is one undo step) with insert and delete buttons. The meshes
// that read the set are rebuilt when a field edit ends.
#include "gui/app.h"
#include "gui/panels.h"

#include "core/modelling/polyline_commands.h"
#include "core/modelling/polyline_edits.h"

#include <imgui.h>

namespace adit::gui {
namespace {

// What a row's buttons asked for, applied after the table is drawn (the
// data being drawn must not change under it).
// A refused edit (e.g. deleting below the minimum) goes to the log and
// changes nothing; caught here so the ImGui stacks stay balanced.
template <class Edit>
void guarded(App& app, Edit edit) {
  try {
    edit();
  } catch (const std::exception& e) {
    app.log.error(e.what());
  }
}

struct RowAction {
  enum class Kind { None, Insert, Delete } kind = Kind::None;
  std::size_t vertex = 0;
};

void vertex_rows(App& app, core::EntityId set, std::size_t index, const Polyline& polyline, RowAction& action) {
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_SizingStretchProp;
  const float rows = float(std::min<std::size_t>(polyline.points.size(), 10) + 1);
  if (!ImGui::BeginTable("vertices", 5, flags, ImVec2(0.0f, rows * ImGui::GetFrameHeightWithSpacing()))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed);
  ImGui::TableSetupColumn("x");
  ImGui::TableSetupColumn("y");
  ImGui::TableSetupColumn("z");
  ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed);
  ImGui::TableHeadersRow();
  ImGuiListClipper clipper;  // long DXF polylines: draw only the visible rows
  clipper.Begin(int(polyline.points.size()));
  while (clipper.Step()) {
    for (int row = clipper.DisplayStart; row < clipper.DisplayEnd; ++row) {
      const std::size_t v = std::size_t(row);
      ImGui::PushID(row);
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%d", row + 1);
      Vec3 p = polyline.points[v];
      double* coordinates[3] = {&p.x, &p.y, &p.z};
      bool changed = false, finished = false;
      for (int c = 0; c < 3; ++c) {
        ImGui::TableNextColumn();
        ImGui::PushID(c);
        ImGui::SetNextItemWidth(-1.0f);
        changed |= ImGui::DragScalar("##c", ImGuiDataType_Double, coordinates[c], 0.05f, nullptr, nullptr, "%.3f");
        finished |= ImGui::IsItemDeactivatedAfterEdit();
        if (ImGui::IsItemActive()) app.modelling.hold_rebuild();
        ImGui::PopID();
      }
      if (changed) guarded(app, [&] { core::move_vertex(app.undo_stack, app.document, set, index, v, p, true); });
      if (finished) core::end_vertex_drag(app.undo_stack);
      ImGui::TableNextColumn();
      if (ImGui::SmallButton("+")) action = {RowAction::Kind::Insert, v};
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("insert a vertex after this one (segment midpoint)");
      ImGui::SameLine();
      if (ImGui::SmallButton("x")) action = {RowAction::Kind::Delete, v};
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("delete this vertex");
      ImGui::PopID();
    }
  }
  ImGui::EndTable();
}

}  // namespace

void draw_polyline_editor(App& app, const core::Entity& entity) {
  const core::EntityId set = entity.id;
  const auto& data = std::get<core::PolylineSetData>(entity.data);
  if (ImGui::Button("Add polyline...")) {
    app.modelling.typed = TypedPolylineForm{};
    app.modelling.typed.open = true;
    app.modelling.typed.into = set;
  }
  ImGui::SameLine();
  if (ImGui::Button("Draw...")) {
    app.modelling.draw_window_open = true;
    app.modelling.tool.start(set);
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Drag the vertex handles in the viewport: they move on the work plane (Geometry > Draw).");
  ImGui::PopStyleColor();
  // Copies: a command below may replace the data being drawn.
  const std::vector<Polyline> polylines = data.polylines;
  for (std::size_t i = 0; i < polylines.size(); ++i) {
    const Polyline& polyline = polylines[i];
    ImGui::PushID(int(i));
    const std::string title = "polyline " + std::to_string(i + 1) +
                              (polyline.name.empty() ? "" : " '" + polyline.name + "'") + " (" +
                              std::to_string(polyline.points.size()) + " points)";
    if (ImGui::TreeNodeEx("polyline", polylines.size() == 1 ? ImGuiTreeNodeFlags_DefaultOpen : 0, "%s",
                          title.c_str())) {
      bool closed = polyline.closed;
      if (ImGui::Checkbox("closed", &closed))
        guarded(app, [&] { core::toggle_closed(app.undo_stack, app.document, set, i); });
      ImGui::SameLine();
      const bool delete_polyline = ImGui::SmallButton("Delete polyline");
      RowAction action;
      vertex_rows(app, set, i, polyline, action);
      if (action.kind == RowAction::Kind::Insert)
        guarded(app, [&] { core::insert_vertex(app.undo_stack, app.document, set, i, action.vertex); });
      else if (action.kind == RowAction::Kind::Delete)
        guarded(app, [&] { core::delete_vertex(app.undo_stack, app.document, set, i, action.vertex); });
      ImGui::TreePop();
      if (delete_polyline) {
        guarded(app, [&] { core::delete_polyline(app.undo_stack, app.document, set, i); });
        ImGui::PopID();
        break;  // the indices after it changed
      }
    }
    ImGui::PopID();
  }
}

}  // namespace adit::gui
