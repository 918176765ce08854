// adit::core::Document: the model being edited, owned by whoever opens it
// (no global state). Entities keep stable ids that are never reused, so undo
// of a remove brings back the same id. Observers are told of every change.
// User edits go through commands on an UndoStack (commands.h); the mutating
// functions here are what those commands call.
#pragma once

#include "core/document/entity.h"
#include "core/model/model.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace adit::core {

// A model's "level_plans" entry as it opened (render/level_plans.h shows it
// as a drawing polyline set and a plan cutting plane layer). Saving writes
// the entry again, not those two entities, with the layer's later edits
// (field, grid, elevation, parameters) carried into it.
struct DocumentLevelPlan {
  LevelPlanSpec spec;
  // kNoEntity: the plan did not open (its drawing was unreadable); it is
  // saved as it was read.
  EntityId layer = kNoEntity;
  EntityId drawing = kNoEntity;
  ParamValues opened_parameters;  // the layer's parameters as it opened
};
bool operator==(const DocumentLevelPlan& a, const DocumentLevelPlan& b);

// Everything in a model that is not an entity.
struct DocumentSettings {
  Units units;
  Axes axes;
  MaterialSpec material;
  std::vector<MaterialSpec> materials;
  FieldStressSpec field_stress;
  AnalysisSpec analysis;
  std::map<std::string, std::string> plugins;  // interface kind -> plugin id
  std::vector<DocumentLevelPlan> level_plans;
};
bool operator==(const DocumentSettings& a, const DocumentSettings& b);

struct DocumentChange {
  enum class Kind { Added, Removed, Renamed, DataChanged, SettingsChanged, Reset };
  Kind kind;
  EntityId id = kNoEntity;  // kNoEntity for SettingsChanged / Reset
};

class Document {
 public:
  using Observer = std::function<void(const DocumentChange&)>;

  Document() = default;
  Document(const Document&) = delete;  // observers belong to one document
  Document& operator=(const Document&) = delete;

  // ---- entities (ordered by id, i.e. by creation)
  EntityId add(std::string name, EntityData data);  // new id
  // Puts back an entity removed earlier, with its id (undo of remove).
  // Throws adit::Error when the id is in use or was never handed out.
  void restore(Entity entity);
  Entity remove(EntityId id);  // throws adit::Error when unknown
  void rename(EntityId id, std::string name);
  void set_data(EntityId id, EntityData data);

  const Entity* find(EntityId id) const;
  const Entity& at(EntityId id) const;  // throws adit::Error when unknown
  bool contains(EntityId id) const { return entities_.count(id) != 0; }
  std::vector<EntityId> ids() const;
  std::vector<EntityId> ids(EntityKind kind) const;
  std::size_t size() const { return entities_.size(); }
  // First entity of that kind with that name, or kNoEntity.
  EntityId find_by_name(EntityKind kind, const std::string& name) const;
  // base, or base + " 2", " 3", ... so that no entity of that kind has it.
  std::string unique_name(EntityKind kind, const std::string& base) const;
  EntityId next_id() const { return next_id_; }

  // Surface parts whose recipe reads polyline set `polyline_set` (to rebuild
  // them when it changes).
  std::vector<EntityId> parts_depending_on(EntityId polyline_set) const;

  // ---- settings
  const DocumentSettings& settings() const { return settings_; }
  void set_settings(DocumentSettings settings);
  void set_material(MaterialSpec material);
  void set_field_stress(FieldStressSpec field_stress);
  void set_analysis(AnalysisSpec analysis);

  // ---- whole-document
  void clear();  // empty, default settings; ids keep counting up

  // ---- change notification (called after the change)
  int subscribe(Observer observer);  // returns a token
  void unsubscribe(int token);

 private:
  Entity& mutable_at(EntityId id);
  void notify(DocumentChange change);

  std::map<EntityId, Entity> entities_;
  DocumentSettings settings_;
  EntityId next_id_ = 1;
  std::map<int, Observer> observers_;
  int next_token_ = 1;
};

}  // namespace adit::core
