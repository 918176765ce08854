#include "gui/param_form.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <cmath>
#include <optional>

namespace adit::gui {
namespace {

ParamValue current(const ParamDesc& desc, const ParamValues& values) {
  if (!values.has(desc.name)) return desc.default_value;
  return values.all().at(desc.name);
}

void tooltip(const ParamDesc& desc) {
  if (desc.help.empty() || !ImGui::IsItemHovered()) return;
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
  ImGui::TextUnformatted(desc.help.c_str());
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

// Drag speed: a thousandth of a finite range, else relative to the value.
float drag_speed(const ParamDesc& desc, double value) {
  if (std::isfinite(desc.min) && std::isfinite(desc.max) && desc.max > desc.min)
    return float((desc.max - desc.min) / 1000.0);
  return float(std::max(std::fabs(value) * 0.005, 0.001));
}

}  // namespace

std::optional<ParamEdit> param_form(const std::vector<ParamDesc>& descs, const ParamValues& values) {
  std::optional<ParamEdit> edit;
  for (const ParamDesc& desc : descs) {
    ImGui::PushID(desc.name.c_str());
    ParamValue value = current(desc, values);
    bool changed = false;
    const std::string label = desc.name;
    const std::string unit_format = desc.unit.empty() ? "%.4g" : "%.4g " + desc.unit;
    switch (desc.type) {
      case ParamType::Real: {
        double v = std::holds_alternative<double>(value) ? std::get<double>(value)
                   : std::holds_alternative<long long>(value) ? double(std::get<long long>(value))
                                                              : 0.0;
        const double lo = std::isfinite(desc.min) ? desc.min : -1e300;
        const double hi = std::isfinite(desc.max) ? desc.max : 1e300;
        changed = ImGui::DragScalar(label.c_str(), ImGuiDataType_Double, &v, drag_speed(desc, v), &lo, &hi,
                                    unit_format.c_str(), ImGuiSliderFlags_AlwaysClamp);
        value = v;
        break;
      }
      case ParamType::Integer: {
        long long v = std::holds_alternative<long long>(value) ? std::get<long long>(value)
                      : std::holds_alternative<double>(value)  ? (long long)std::get<double>(value)
                                                               : 0;
        const long long lo = std::isfinite(desc.min) ? (long long)desc.min : -(1LL << 53);
        const long long hi = std::isfinite(desc.max) ? (long long)desc.max : (1LL << 53);
        const std::string format = desc.unit.empty() ? "%lld" : "%lld " + desc.unit;
        changed = ImGui::DragScalar(label.c_str(), ImGuiDataType_S64, &v, 0.2f, &lo, &hi, format.c_str(),
                                    ImGuiSliderFlags_AlwaysClamp);
        value = v;
        break;
      }
      case ParamType::Boolean: {
        bool v = std::holds_alternative<bool>(value) && std::get<bool>(value);
        changed = ImGui::Checkbox(label.c_str(), &v);
        value = v;
        break;
      }
      case ParamType::Choice: {
        const std::string v = std::holds_alternative<std::string>(value) ? std::get<std::string>(value) : "";
        if (ImGui::BeginCombo(label.c_str(), v.c_str())) {
          for (const std::string& choice : desc.choices) {
            if (ImGui::Selectable(choice.c_str(), choice == v)) {
              value = choice;
              changed = true;
            }
          }
          ImGui::EndCombo();
        }
        break;
      }
      case ParamType::Text:
      case ParamType::Path: {
        std::string v = std::holds_alternative<std::string>(value) ? std::get<std::string>(value) : "";
        // Applied as typed; the typing merges into one undo step that
        // ends when the field loses focus.
        changed = ImGui::InputText(label.c_str(), &v);
        value = v;
        break;
      }
    }
    tooltip(desc);
    const bool finished = ImGui::IsItemDeactivatedAfterEdit();
    const bool continuous = desc.type == ParamType::Real || desc.type == ParamType::Integer ||
                            desc.type == ParamType::Text || desc.type == ParamType::Path;
    if (changed || finished) edit = ParamEdit{desc.name, value, finished || !continuous};
    ImGui::PopID();
  }
  return edit;
}

}  // namespace adit::gui
