// The Seismic window: per event catalogue its colour and size attributes,
// the time window with Play / Pause, the magnitude range, the count of
// events shown, and the density layer that follows them; the picked
// event's attributes. State and rules are in seismic_state.h.
#include "core/seismic/event_selection.h"
#include "core/seismic/event_time.h"
#include "gui/app.h"
#include "gui/panels.h"
#include "gui/seismic_state.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace adit::gui {
namespace {

constexpr double kDay = 86400.0;

// 4083 -> "4,083"
std::string with_commas(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

bool attribute_combo(const char* label, std::string& value, const std::vector<std::string>& names) {
  bool changed = false;
  if (ImGui::BeginCombo(label, value.c_str())) {
    for (const std::string& name : names)
      if (ImGui::Selectable(name.c_str(), name == value)) {
        value = name;
        changed = true;
      }
    ImGui::EndCombo();
  }
  return changed;
}

// From and to as days since the first event, each with its date-time.
bool time_window(render::EventDisplay& d, CatalogueControls& c, std::pair<double, double> span) {
  const auto [first, last] = span;
  bool windowed = d.filter.from || d.filter.to;
  bool changed = false;
  if (ImGui::Checkbox("Time window", &windowed)) {
    changed = true;
    if (windowed) {
      d.filter.from = first;
      d.filter.to = first + 0.1 * (last - first);
    } else {
      d.filter.from.reset();
      d.filter.to.reset();
      c.playback.playing = false;
    }
  }
  if (!windowed) return changed;
  const double length_days = (last - first) / kDay;
  double from = (d.filter.from.value_or(first) - first) / kDay;
  double to = (d.filter.to.value_or(last) - first) / kDay;
  const double lo = 0.0, hi = length_days;
  if (ImGui::SliderScalar("from (days)", ImGuiDataType_Double, &from, &lo, &hi, "%.2f")) {
    d.filter.from = first + from * kDay;
    if (*d.filter.from > d.filter.to.value_or(last)) d.filter.to = d.filter.from;
    changed = true;
  }
  ImGui::TextDisabled("  %s", core::seismic::format_time(d.filter.from.value_or(first)).c_str());
  if (ImGui::SliderScalar("to (days)", ImGuiDataType_Double, &to, &lo, &hi, "%.2f")) {
    d.filter.to = first + to * kDay;
    if (*d.filter.to < d.filter.from.value_or(first)) d.filter.from = d.filter.to;
    changed = true;
  }
  ImGui::TextDisabled("  %s", core::seismic::format_time(d.filter.to.value_or(last)).c_str());
  if (ImGui::Button(c.playback.playing ? "Pause" : "Play"))
    c.playback.playing = !c.playback.playing;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(6.0f * ImGui::GetFontSize());
  ImGui::DragScalar("days/s", ImGuiDataType_Double, &c.playback.days_per_second, 0.05f, nullptr,
                    nullptr, "%.2f");
  if (c.playback.days_per_second < 0.001) c.playback.days_per_second = 0.001;
  ImGui::SameLine();
  ImGui::Checkbox("loop", &c.playback.loop);
  return changed;
}

bool magnitude_range(render::EventDisplay& d, std::pair<double, double> span) {
  bool ranged = d.filter.min_magnitude || d.filter.max_magnitude;
  bool changed = false;
  if (ImGui::Checkbox("Magnitude range", &ranged)) {
    changed = true;
    if (ranged) {
      d.filter.min_magnitude = span.first;
      d.filter.max_magnitude = span.second;
    } else {
      d.filter.min_magnitude.reset();
      d.filter.max_magnitude.reset();
    }
  }
  if (!ranged) return changed;
  double lo = d.filter.min_magnitude.value_or(span.first),
         hi = d.filter.max_magnitude.value_or(span.second);
  if (ImGui::SliderScalar("min M", ImGuiDataType_Double, &lo, &span.first, &span.second, "%.2f")) {
    d.filter.min_magnitude = lo;
    if (lo > hi) d.filter.max_magnitude = lo;
    changed = true;
  }
  if (ImGui::SliderScalar("max M", ImGuiDataType_Double, &hi, &span.first, &span.second, "%.2f")) {
    d.filter.max_magnitude = hi;
    if (hi < lo) d.filter.min_magnitude = hi;
    changed = true;
  }
  return changed;
}

bool density_form(App& app, CatalogueControls& c, const PointSet& events) {
  DensityLayerSettings& s = c.density;
  bool changed = ImGui::Checkbox("Density layer", &s.enabled);
  if (!s.enabled) return changed;
  int method = s.method == core::seismic::DensityMethod::Count ? 0 : 1;
  if (ImGui::Combo("method", &method, "count\0distribute\0")) {
    s.method = method == 0 ? core::seismic::DensityMethod::Count
                           : core::seismic::DensityMethod::Distribute;
    changed = true;
  }
  int quantity = s.quantity == core::seismic::DensityQuantity::Events ? 0 : 1;
  if (events.attributes.find("energy") &&
      ImGui::Combo("of", &quantity, "events (1/m^3)\0energy (J/m^3)\0")) {
    s.quantity = quantity == 0 ? core::seismic::DensityQuantity::Events
                               : core::seismic::DensityQuantity::Energy;
    changed = true;
  }
  if (ImGui::BeginCombo("grid", s.grid.empty() ? "around the events" : s.grid.c_str())) {
    if (ImGui::Selectable("around the events", s.grid.empty())) {
      s.grid.clear();
      changed = true;
    }
    for (core::EntityId id : app.document.ids(core::EntityKind::Grid)) {
      const core::Entity& grid = app.document.at(id);
      const core::GridSpec& spec = std::get<core::GridData>(grid.data).spec;
      if (spec.cells[0] < 1 || spec.cells[1] < 1 || spec.cells[2] < 1) continue;  // flat: no volume
      if (ImGui::Selectable(grid.name.c_str(), s.grid == grid.name)) {
        s.grid = grid.name;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  if (s.grid.empty() && ImGui::SliderInt("cells", &s.cells, 4, 128)) changed = true;
  if (!c.density_error.empty())
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", c.density_error.c_str());
  else if (!c.density_dataset.empty())
    ImGui::TextDisabled("'%s': %s events, %.4g %s, %.0f ms%s", c.density_dataset.c_str(),
                        with_commas(c.density_inside).c_str(), c.density_total,
                        s.quantity == core::seismic::DensityQuantity::Energy ? "J" : "in the grid",
                        c.density_milliseconds, c.job->busy() ? " (updating)" : "");
  ImGui::TextDisabled("Show it with a cutting plane or isosurface layer of %s.",
                      core::seismic::density_field_name(s.quantity).c_str());
  return changed;
}

void catalogue_section(App& app, const std::string& name, const PointSet& events) {
  render::EventDisplay& d = SeismicState::display(app, name);
  CatalogueControls& c = app.seismic.controls(name);
  const CatalogueSpan span = catalogue_span(events);
  bool changed = false;
  std::size_t shown = events.positions.size();
  try {
    shown = core::seismic::selected_events(events, d.filter).size();
  } catch (const std::exception&) {
  }
  ImGui::Text("%s of %s events", with_commas(shown).c_str(),
              with_commas(events.positions.size()).c_str());
  const std::vector<std::string> attributes = render::colourable_attributes(events);
  std::string colour = render::colour_attribute(events, d);
  if (attribute_combo("colour by", colour, attributes)) {
    d.colour_by = colour;
    changed = true;
  }
  std::string size = render::event_size_name(render::size_law(events, d));
  std::vector<std::string> laws;
  for (const char* law : {"magnitude", "energy"})
    if (events.attributes.find(law)) laws.push_back(law);
  laws.push_back("none");
  if (attribute_combo("size by", size, laws)) {
    d.size_by = render::parse_event_size(size);
    changed = true;
  }
  if (span.time) changed |= time_window(d, c, *span.time);
  if (span.magnitude) changed |= magnitude_range(d, *span.magnitude);
  ImGui::Separator();
  changed |= density_form(app, c, events);
  if (changed) app.seismic.changed(app, name);
}

void picked_event_window(App& app) {
  const auto& pick = app.viewport.picked_event();
  if (!pick) return;
  ImGui::SetNextWindowBgAlpha(0.85f);
  bool open = true;
  if (ImGui::Begin("Picked event", &open,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::TextDisabled("%s, event %zu", pick->dataset.c_str(), pick->event + 1);
    for (const auto& [key, value] : pick->attributes)
      ImGui::Text("%-12s %s", key.c_str(), value.c_str());
  }
  ImGui::End();
  if (!open) app.viewport.clear_pick();
}

// A sensor's name and position (to the millimetre, as the sensor file
// gives it) and its other columns, beside the picked event's window.
void picked_sensor_window(App& app) {
  const auto& pick = app.viewport.picked_sensor();
  if (!pick) return;
  // Top right of the viewport, where the picked point's values show.
  const ImGuiViewport* screen = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(screen->WorkPos.x + screen->WorkSize.x - 10.0f * ImGui::GetFontSize(),
                                 screen->WorkPos.y + 10.0f),
                          ImGuiCond_Appearing, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  bool open = true;
  if (ImGui::Begin("Picked sensor", &open,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::Dummy(ImVec2(11.0f * ImGui::GetFontSize(), 0.0f));  // room for the title
    ImGui::TextDisabled("%s, sensor %zu", pick->dataset.c_str(), pick->sensor + 1);
    ImGui::Text("%-12s %s", "name", pick->name.c_str());
    ImGui::Text("%-12s %.3f", "x", pick->position.x);
    ImGui::Text("%-12s %.3f", "y", pick->position.y);
    ImGui::Text("%-12s %.3f", "z", pick->position.z);
    for (const auto& [key, value] : pick->attributes) ImGui::Text("%-12s %.6g", key.c_str(), value);
  }
  ImGui::End();
  if (!open) app.viewport.clear_pick();
}

}  // namespace

void draw_seismic_panel(App& app) {
  const auto catalogues = SeismicState::catalogues(app);
  picked_event_window(app);
  picked_sensor_window(app);
  if (catalogues.empty()) return;
  const ImGuiViewport* screen = ImGui::GetMainViewport();
  // Bottom right of the viewport, above the log, clear of the colour bars.
  const float font = ImGui::GetFontSize();
  const float log_height = std::clamp(screen->WorkSize.y * 0.2f, 110.0f, 220.0f);
  ImGui::SetNextWindowPos(ImVec2(screen->WorkPos.x + screen->WorkSize.x - 0.5f * font,
                                 screen->WorkPos.y + screen->WorkSize.y - log_height - 0.5f * font),
                          ImGuiCond_FirstUseEver, ImVec2(1.0f, 1.0f));
  ImGui::SetNextWindowSize(ImVec2(24.0f * font, 0.42f * screen->WorkSize.y),
                           ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.9f);
  if (ImGui::Begin("Seismic", nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    for (const auto& [name, events] : catalogues) {
      ImGui::PushID(name.c_str());
      if (ImGui::CollapsingHeader(name.c_str(), ImGuiTreeNodeFlags_DefaultOpen))
        catalogue_section(app, name, *events);
      ImGui::PopID();
    }
  }
  ImGui::End();
}

}  // namespace adit::gui
