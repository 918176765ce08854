// The edits a user makes, as undo commands. Each stores the old and the new
// value (host-side data), so undo and redo restore the exact state.
#pragma once

#include "core/document/undo_stack.h"

#include <memory>
#include <optional>
#include <string>

namespace adit::core {

// Merge ids of the commands that merge repeated edits.
enum MergeId : int {
  kMergeSetParameter = 1,
  kMergeSetEntityData = 2,
  kMergeSetFieldStress = 3,
  kMergeSetMaterial = 4,
  kMergeSetVisualProperty = 5,
};

// Add an entity; after redo, id() is its (stable) id, the same on each redo.
class AddEntityCommand : public UndoCommand {
 public:
  AddEntityCommand(std::string name, EntityData data);
  void redo(Document& document) override;
  void undo(Document& document) override;
  std::string text() const override;
  std::size_t approximate_bytes() const override;
  EntityId id() const { return entity_.id; }

 private:
  Entity entity_;
};

class RemoveEntityCommand : public UndoCommand {
 public:
  explicit RemoveEntityCommand(EntityId id);
  void redo(Document& document) override;
  void undo(Document& document) override;
  std::string text() const override;
  std::size_t approximate_bytes() const override;

 private:
  EntityId id_;
  Entity removed_;
};

class RenameEntityCommand : public UndoCommand {
 public:
  RenameEntityCommand(EntityId id, std::string new_name);
  void redo(Document& document) override;
  void undo(Document& document) override;
  std::string text() const override;

 private:
  EntityId id_;
  std::string old_name_, new_name_;
};

// Replace an entity's data (e.g. a polyline set's points). With
// merge_repeats, repeated pushes for one entity merge (dragging a vertex is
// one step); the GUI calls UndoStack::break_merge() when the drag ends.
class SetEntityDataCommand : public UndoCommand {
 public:
  SetEntityDataCommand(EntityId id, EntityData new_data, std::string text = "Edit",
                       bool merge_repeats = false);
  void redo(Document& document) override;
  void undo(Document& document) override;
  std::string text() const override { return text_; }
  int merge_id() const override { return merge_repeats_ ? kMergeSetEntityData : -1; }
  bool merge_with(const UndoCommand& next) override;
  // True when a polyline set was edited back to where it started.
  bool is_obsolete() const override;
  std::size_t approximate_bytes() const override;

 private:
  EntityId id_;
  std::optional<EntityData> old_data_;
  EntityData new_data_;
  std::string text_;
  bool merge_repeats_;
};

// Set one plugin parameter of a surface part, dataset or visual layer, or of
// the analysis (target kNoEntity). Repeated edits of the same parameter of
// the same target merge (a slider drag is one step).
class SetParameterCommand : public UndoCommand {
 public:
  SetParameterCommand(EntityId target, std::string parameter, ParamValue value);
  void redo(Document& document) override;
  void undo(Document& document) override;
  std::string text() const override;
  int merge_id() const override { return kMergeSetParameter; }
  bool merge_with(const UndoCommand& next) override;
  bool is_obsolete() const override;

 private:
  EntityId target_;
  std::string parameter_;
  std::optional<ParamValue> old_value_;  // nullopt: was not set
  ParamValue new_value_;
  bool captured_ = false;
};

class SetFieldStressCommand : public UndoCommand {
 public:
  explicit SetFieldStressCommand(FieldStressSpec new_value);
  void redo(Document& document) override;
  void undo(Document& document) override;
  std::string text() const override { return "Set field stress"; }
  int merge_id() const override { return kMergeSetFieldStress; }
  bool merge_with(const UndoCommand& next) override;
  bool is_obsolete() const override;

 private:
  std::optional<FieldStressSpec> old_value_;
  FieldStressSpec new_value_;
};

class SetMaterialCommand : public UndoCommand {
 public:
  explicit SetMaterialCommand(MaterialSpec new_value);
  void redo(Document& document) override;
  void undo(Document& document) override;
  std::string text() const override { return "Set material"; }
  int merge_id() const override { return kMergeSetMaterial; }
  bool merge_with(const UndoCommand& next) override;
  bool is_obsolete() const override;

 private:
  std::optional<MaterialSpec> old_value_;
  MaterialSpec new_value_;
};

// Visible flag or visualizer plugin of a visual layer (its parameters go
// through SetParameterCommand). Repeated edits of one layer merge.
class SetVisualLayerCommand : public UndoCommand {
 public:
  static std::unique_ptr<SetVisualLayerCommand> visible(EntityId layer, bool visible);
  static std::unique_ptr<SetVisualLayerCommand> plugin(EntityId layer, std::string plugin);
  void redo(Document& document) override;
  void undo(Document& document) override;
  std::string text() const override { return text_; }
  int merge_id() const override { return kMergeSetVisualProperty; }
  bool merge_with(const UndoCommand& next) override;
  bool is_obsolete() const override;

 private:
  SetVisualLayerCommand(EntityId layer, std::string text);
  EntityId layer_;
  std::string text_;
  std::optional<bool> visible_;
  std::optional<std::string> plugin_;
  std::optional<VisualLayerData> old_, new_;
};

}  // namespace adit::core
