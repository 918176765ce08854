#include "core/document/document.h"

#include <adit/error.h>

namespace adit::core {

bool operator==(const DocumentLevelPlan& a, const DocumentLevelPlan& b) {
  return a.spec == b.spec && a.layer == b.layer && a.drawing == b.drawing &&
         a.opened_parameters.all() == b.opened_parameters.all();
}

bool operator==(const DocumentSettings& a, const DocumentSettings& b) {
  return a.units.length == b.units.length && a.units.stress == b.units.stress &&
         a.axes == b.axes && a.material == b.material && a.materials == b.materials &&
         a.field_stress == b.field_stress && a.analysis == b.analysis && a.plugins == b.plugins &&
         a.level_plans == b.level_plans;
}

EntityId Document::add(std::string name, EntityData data) {
  const EntityId id = next_id_++;
  entities_.emplace(id, Entity{id, std::move(name), std::move(data)});
  notify({DocumentChange::Kind::Added, id});
  return id;
}

void Document::restore(Entity entity) {
  if (entity.id == kNoEntity || entity.id >= next_id_)
    throw Error("cannot restore entity " + std::to_string(entity.id) + ": id was never handed out");
  if (entities_.count(entity.id))
    throw Error("cannot restore entity " + std::to_string(entity.id) + ": id is in use");
  const EntityId id = entity.id;
  entities_.emplace(id, std::move(entity));
  notify({DocumentChange::Kind::Added, id});
}

Entity Document::remove(EntityId id) {
  auto it = entities_.find(id);
  if (it == entities_.end()) throw Error("no entity with id " + std::to_string(id));
  Entity removed = std::move(it->second);
  entities_.erase(it);
  notify({DocumentChange::Kind::Removed, id});
  return removed;
}

void Document::rename(EntityId id, std::string name) {
  mutable_at(id).name = std::move(name);
  notify({DocumentChange::Kind::Renamed, id});
}

void Document::set_data(EntityId id, EntityData data) {
  Entity& entity = mutable_at(id);
  if (data.index() != entity.data.index())
    throw Error("entity '" + entity.name + "' is a " + entity_kind_name(entity.kind()) +
                "; its data cannot become a " + entity_kind_name(kind_of(data)));
  entity.data = std::move(data);
  notify({DocumentChange::Kind::DataChanged, id});
}

const Entity* Document::find(EntityId id) const {
  auto it = entities_.find(id);
  return it == entities_.end() ? nullptr : &it->second;
}

const Entity& Document::at(EntityId id) const {
  const Entity* entity = find(id);
  if (!entity) throw Error("no entity with id " + std::to_string(id));
  return *entity;
}

Entity& Document::mutable_at(EntityId id) {
  auto it = entities_.find(id);
  if (it == entities_.end()) throw Error("no entity with id " + std::to_string(id));
  return it->second;
}

std::vector<EntityId> Document::ids() const {
  std::vector<EntityId> out;
  for (const auto& [id, entity] : entities_) out.push_back(id);
  return out;
}

std::vector<EntityId> Document::ids(EntityKind kind) const {
  std::vector<EntityId> out;
  for (const auto& [id, entity] : entities_)
    if (entity.kind() == kind) out.push_back(id);
  return out;
}

EntityId Document::find_by_name(EntityKind kind, const std::string& name) const {
  for (const auto& [id, entity] : entities_)
    if (entity.kind() == kind && entity.name == name) return id;
  return kNoEntity;
}

std::string Document::unique_name(EntityKind kind, const std::string& base) const {
  if (find_by_name(kind, base) == kNoEntity) return base;
  for (int n = 2;; ++n) {
    std::string candidate = base + " " + std::to_string(n);
    if (find_by_name(kind, candidate) == kNoEntity) return candidate;
  }
}

std::vector<EntityId> Document::parts_depending_on(EntityId polyline_set) const {
  std::vector<EntityId> out;
  for (const auto& [id, entity] : entities_) {
    const auto* part = std::get_if<SurfacePartData>(&entity.data);
    if (!part) continue;
    for (const PartInputRef& input : part->inputs)
      if (!input.polyline && input.polyline_set == polyline_set) {
        out.push_back(id);
        break;
      }
  }
  return out;
}

void Document::set_settings(DocumentSettings settings) {
  settings_ = std::move(settings);
  notify({DocumentChange::Kind::SettingsChanged, kNoEntity});
}

void Document::set_material(MaterialSpec material) {
  settings_.material = std::move(material);
  notify({DocumentChange::Kind::SettingsChanged, kNoEntity});
}

void Document::set_field_stress(FieldStressSpec field_stress) {
  settings_.field_stress = std::move(field_stress);
  notify({DocumentChange::Kind::SettingsChanged, kNoEntity});
}

void Document::set_analysis(AnalysisSpec analysis) {
  settings_.analysis = std::move(analysis);
  notify({DocumentChange::Kind::SettingsChanged, kNoEntity});
}

void Document::clear() {
  entities_.clear();
  settings_ = DocumentSettings{};
  notify({DocumentChange::Kind::Reset, kNoEntity});
}

int Document::subscribe(Observer observer) {
  const int token = next_token_++;
  observers_.emplace(token, std::move(observer));
  return token;
}

void Document::unsubscribe(int token) { observers_.erase(token); }

void Document::notify(DocumentChange change) {
  // Copy so an observer may unsubscribe itself while being called.
  const auto observers = observers_;
  for (const auto& [token, observer] : observers) observer(change);
}

}  // namespace adit::core
