// The Analysis > Line query window: the two ends (typed, or the viewport's
// last pick), the samples, the field shown, Evaluate on the worker, the
// graph (distance on x, the field on y, round-number ticks) drawn with
// ImDrawList, and CSV / PNG export of the last evaluation.
#include "gui/app.h"
#include "gui/panels.h"

#include <adit/error.h>

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>

namespace adit::gui {
namespace {

void end_input(App& app, const char* label, const char* pick_label, double (&point)[3]) {
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 18.0f);
  ImGui::InputScalarN(label, ImGuiDataType_Double, point, 3, nullptr, nullptr, "%.3f");
  ImGui::SameLine();
  const auto& hit = app.viewport.picked();
  ImGui::BeginDisabled(!hit);
  if (ImGui::Button(pick_label) && hit) {
    point[0] = hit->position.x;
    point[1] = hit->position.y;
    point[2] = hit->position.z;
  }
  ImGui::EndDisabled();
}

void draw_graph(const GraphData& data, const std::string& field) {
  const float em = ImGui::GetFontSize();
  ImVec2 size = ImGui::GetContentRegionAvail();
  size.x = std::max(size.x, 20 * em);
  size.y = std::max(size.y - ImGui::GetFrameHeightWithSpacing(), 12 * em);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##graph", size);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text),
              grid = ImGui::GetColorU32(ImGuiCol_Separator), line = IM_COL32(90, 160, 255, 255);
  const float left = origin.x + 5 * em, right = origin.x + size.x - em, top = origin.y + 1.6f * em,
              bottom = origin.y + size.y - 2.8f * em;
  auto sx = [&](double d) {
    return float(left + (d - data.x_lo) / (data.x_hi - data.x_lo) * (right - left));
  };
  auto sy = [&](double v) {
    return float(bottom - (v - data.y_lo) / (data.y_hi - data.y_lo) * (bottom - top));
  };
  const std::vector<double> xt = round_ticks(data.x_lo, data.x_hi),
                            yt = round_ticks(data.y_lo, data.y_hi);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
  for (double t : xt) {
    draw->AddLine({sx(t), top}, {sx(t), bottom}, grid);
    draw->AddLine({sx(t), bottom}, {sx(t), bottom + 0.4f * em}, text);
    const std::string label = tick_label(t, xstep);
    draw->AddText({sx(t) - ImGui::CalcTextSize(label.c_str()).x / 2, bottom + 0.5f * em}, text,
                  label.c_str());
  }
  for (double t : yt) {
    draw->AddLine({left, sy(t)}, {right, sy(t)}, grid);
    draw->AddLine({left - 0.4f * em, sy(t)}, {left, sy(t)}, text);
    const std::string label = tick_label(t, ystep);
    draw->AddText({left - 0.6f * em - ImGui::CalcTextSize(label.c_str()).x, sy(t) - em / 2}, text,
                  label.c_str());
  }
  draw->AddLine({left, top}, {left, bottom}, text, 2);
  draw->AddLine({left, bottom}, {right, bottom}, text, 2);
  const char* x_title = "distance along the line (m)";
  draw->AddText({(left + right - ImGui::CalcTextSize(x_title).x) / 2, bottom + 1.6f * em}, text,
                x_title);
  draw->AddText({left, origin.y}, text, field_label(field).c_str());
  for (std::size_t i = 1; i < data.value.size(); ++i) {
    if (std::isnan(data.value[i - 1]) || std::isnan(data.value[i])) continue;  // inside an opening
    draw->AddLine({sx(data.distance[i - 1]), sy(data.value[i - 1])},
                  {sx(data.distance[i]), sy(data.value[i])}, line, 2);
  }
}

// One export row: the path and its button; errors go to the log.
void export_row(App& app, const char* id, std::string& path, const char* button, bool png) {
  ImGui::PushID(id);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 16.0f);
  ImGui::InputText("##path", &path);
  ImGui::SameLine();
  if (ImGui::Button(button)) {
    try {
      if (png)
        app.write_line_query_png(path, app.line_query.field);
      else
        app.write_line_query_csv(path);
      app.log.info("line query: wrote " + path);
    } catch (const std::exception& e) {
      app.log.error(e.what());
    }
  }
  ImGui::PopID();
}

}  // namespace

void draw_line_query_window(App& app) {
  LineQueryState& state = app.line_query;
  if (!state.open) return;
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowSize({40 * em, 34 * em}, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Line query", &state.open)) {
    ImGui::End();
    return;
  }
  end_input(app, "start X,Y,Z", "From the last pick##start", state.start);
  end_input(app, "end X,Y,Z", "From the last pick##end", state.end);
  ImGui::SetNextItemWidth(8 * em);
  ImGui::InputInt("samples", &state.samples);
  state.samples = std::clamp(state.samples, 2, 1000000);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(10 * em);
  std::vector<std::string> fields = {"sxx", "syy", "szz", "sxy", "syz", "szx",
                                     "s1",  "s2",  "s3",  "ux",  "uy",  "uz"};
  if (state.result) fields = core::query_fields(*state.result);
  if (ImGui::BeginCombo("field", state.field.c_str())) {
    for (const std::string& name : fields)
      if (ImGui::Selectable(name.c_str(), name == state.field)) state.field = name;
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(!app.has_solution() || app.worker.busy());
  if (ImGui::Button("Evaluate")) app.run_line_query();
  ImGui::EndDisabled();
  if (!app.has_solution()) ImGui::TextDisabled("Run the analysis first (Analysis > Run).");
  if (state.result) {
    export_row(app, "csv", state.csv_path, "Export CSV", false);
    export_row(app, "png", state.png_path, "Export PNG", true);
    std::optional<GraphData> data;
    try {
      data = graph_data(*state.result, state.field);
    } catch (const std::exception& e) {
      ImGui::TextUnformatted(e.what());
    }
    if (data)
      draw_graph(*data, state.field);
    else
      ImGui::TextDisabled("Every point of the line is inside an opening.");
  }
  ImGui::End();
}

}  // namespace adit::gui
