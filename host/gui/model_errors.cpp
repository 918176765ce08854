#include "gui/model_errors.h"

#include <algorithm>
#include <cctype>
#include <optional>

namespace adit::gui {
namespace {

// The entity kind whose entities a model list becomes.
std::optional<core::EntityKind> list_kind(const std::string& section) {
  if (section == "excavations" || section == "excavation") return core::EntityKind::Excavation;
  if (section == "polyline_sets") return core::EntityKind::PolylineSet;
  if (section == "grids") return core::EntityKind::Grid;
  if (section == "datasets") return core::EntityKind::Dataset;
  if (section == "visuals") return core::EntityKind::VisualLayer;
  return std::nullopt;
}

// Whether the settings section an error names differs now from when opened.
bool settings_section_changed(const std::string& section, const core::DocumentSettings& now,
                              const core::DocumentSettings& opened) {
  if (section == "material") return !(now.material == opened.material);
  if (section == "materials") return !(now.materials == opened.materials);
  if (section == "field_stress") return !(now.field_stress == opened.field_stress);
  if (section == "analysis") return !(now.analysis == opened.analysis);
  if (section == "plugins") return now.plugins != opened.plugins;
  if (section == "axes") return !(now.axes == opened.axes);
  if (section == "units")
    return now.units.length != opened.units.length || now.units.stress != opened.units.stress;
  return false;
}

}  // namespace

std::string error_section(const std::string& error) {
  std::size_t end = 0;
  while (end < error.size() &&
         (std::isalnum(static_cast<unsigned char>(error[end])) || error[end] == '_'))
    ++end;
  if (end == 0 || end == error.size()) return "";
  const char next = error[end];
  return next == '.' || next == '[' || next == ':' ? error.substr(0, end) : "";
}

void ModelErrorList::reset(std::vector<std::string> errors, const core::Document& document) {
  entries_.clear();
  parked_.clear();
  for (std::string& text : errors) {
    const std::string section = error_section(text);
    entries_.push_back({std::move(text), section});
  }
  opened_ = document.settings();
  kinds_.clear();
  for (const core::EntityId id : document.ids()) kinds_[id] = document.at(id).kind();
}

void ModelErrorList::on_change(const core::DocumentChange& change, const core::Document& document) {
  using Kind = core::DocumentChange::Kind;
  if (change.kind == Kind::Reset) return;  // a new document: the caller resets the list
  if (change.kind == Kind::SettingsChanged) {
    // Parked while its section differs from the one opened; an undo back to
    // the opened (default) value brings the error back.
    const auto changed = [&](const Entry& entry) {
      return settings_section_changed(entry.section, document.settings(), opened_);
    };
    for (auto it = parked_.begin(); it != parked_.end();) {
      if (changed(*it)) {
        ++it;
        continue;
      }
      entries_.push_back(std::move(*it));
      it = parked_.erase(it);
    }
    for (auto it = entries_.begin(); it != entries_.end();) {
      if (!changed(*it)) {
        ++it;
        continue;
      }
      parked_.push_back(std::move(*it));
      it = entries_.erase(it);
    }
    return;
  }
  if (const core::Entity* entity = document.find(change.id)) kinds_[change.id] = entity->kind();
  const auto known = kinds_.find(change.id);  // a removed entity is no longer in the document
  if (known == kinds_.end()) return;
  const core::EntityKind edited = known->second;
  entries_.erase(
      std::remove_if(entries_.begin(), entries_.end(),
                     [&](const Entry& entry) { return list_kind(entry.section) == edited; }),
      entries_.end());
}

void ModelErrorList::accept(std::size_t index) {
  if (index < entries_.size()) entries_.erase(entries_.begin() + std::ptrdiff_t(index));
}

}  // namespace adit::gui
