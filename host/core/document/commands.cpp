#include "core/document/commands.h"

#include <adit/error.h>

namespace adit::core {
namespace {

std::string quoted(const std::string& name) { return "'" + name + "'"; }

bool same_params(const ParamValues& a, const ParamValues& b) { return a.all() == b.all(); }

bool same_visual(const VisualLayerData& a, const VisualLayerData& b) {
  return a.plugin == b.plugin && a.visible == b.visible && same_params(a.parameters, b.parameters);
}

ParamValues without(const ParamValues& values, const std::string& name) {
  // ParamValues has no erase; rebuild it without that entry.
  ParamValues out;
  for (const auto& [key, value] : values.all())
    if (key != name) out.set(key, value);
  return out;
}

// The parameters a SetParameterCommand edits: of a part, dataset or visual
// layer, or of the analysis when target is kNoEntity.
ParamValues current_params(const Document& document, EntityId target) {
  if (target == kNoEntity) return document.settings().analysis.parameters;
  const Entity& entity = document.at(target);
  if (auto* part = std::get_if<SurfacePartData>(&entity.data)) return part->parameters;
  if (auto* dataset = std::get_if<DatasetData>(&entity.data)) return dataset->parameters;
  if (auto* layer = std::get_if<VisualLayerData>(&entity.data)) return layer->parameters;
  throw Error(std::string("a ") + entity_kind_name(entity.kind()) + " has no parameters");
}

void store_params(Document& document, EntityId target, ParamValues values) {
  if (target == kNoEntity) {
    AnalysisSpec analysis = document.settings().analysis;
    analysis.parameters = std::move(values);
    document.set_analysis(std::move(analysis));
    return;
  }
  EntityData data = document.at(target).data;
  if (auto* part = std::get_if<SurfacePartData>(&data)) part->parameters = std::move(values);
  if (auto* dataset = std::get_if<DatasetData>(&data)) dataset->parameters = std::move(values);
  if (auto* layer = std::get_if<VisualLayerData>(&data)) layer->parameters = std::move(values);
  document.set_data(target, std::move(data));
}

}  // namespace

// ---- AddEntityCommand

AddEntityCommand::AddEntityCommand(std::string name, EntityData data)
    : entity_{kNoEntity, std::move(name), std::move(data)} {}

void AddEntityCommand::redo(Document& document) {
  if (entity_.id == kNoEntity)
    entity_.id = document.add(entity_.name, entity_.data);
  else
    document.restore(entity_);  // redo after undo: the same id again
}

void AddEntityCommand::undo(Document& document) { entity_ = document.remove(entity_.id); }

std::string AddEntityCommand::text() const {
  return std::string("Add ") + entity_kind_name(entity_.kind()) + " " + quoted(entity_.name);
}

std::size_t AddEntityCommand::approximate_bytes() const {
  return sizeof(*this) + core::approximate_bytes(entity_);
}

// ---- RemoveEntityCommand

RemoveEntityCommand::RemoveEntityCommand(EntityId id) : id_(id) {}

void RemoveEntityCommand::redo(Document& document) { removed_ = document.remove(id_); }

void RemoveEntityCommand::undo(Document& document) { document.restore(removed_); }

std::string RemoveEntityCommand::text() const {
  return std::string("Remove ") + entity_kind_name(removed_.kind()) + " " + quoted(removed_.name);
}

std::size_t RemoveEntityCommand::approximate_bytes() const {
  return sizeof(*this) + core::approximate_bytes(removed_);
}

// ---- RenameEntityCommand

RenameEntityCommand::RenameEntityCommand(EntityId id, std::string new_name)
    : id_(id), new_name_(std::move(new_name)) {}

void RenameEntityCommand::redo(Document& document) {
  old_name_ = document.at(id_).name;
  document.rename(id_, new_name_);
}

void RenameEntityCommand::undo(Document& document) { document.rename(id_, old_name_); }

std::string RenameEntityCommand::text() const {
  return "Rename " + quoted(old_name_) + " to " + quoted(new_name_);
}

// ---- SetEntityDataCommand

SetEntityDataCommand::SetEntityDataCommand(EntityId id, EntityData new_data, std::string text,
                                           bool merge_repeats)
    : id_(id), new_data_(std::move(new_data)), text_(std::move(text)),
      merge_repeats_(merge_repeats) {}

void SetEntityDataCommand::redo(Document& document) {
  EntityData old = document.at(id_).data;
  document.set_data(id_, new_data_);
  if (!old_data_) old_data_ = std::move(old);
}

void SetEntityDataCommand::undo(Document& document) { document.set_data(id_, *old_data_); }

bool SetEntityDataCommand::merge_with(const UndoCommand& next) {
  auto* other = dynamic_cast<const SetEntityDataCommand*>(&next);
  if (!other || other->id_ != id_ || !merge_repeats_) return false;
  new_data_ = other->new_data_;
  return true;
}

bool SetEntityDataCommand::is_obsolete() const {
  if (!old_data_) return false;
  auto* before = std::get_if<PolylineSetData>(&*old_data_);
  auto* after = std::get_if<PolylineSetData>(&new_data_);
  if (!before || !after || before->polylines.size() != after->polylines.size()) return false;
  for (std::size_t i = 0; i < before->polylines.size(); ++i)
    if (!same_polyline(before->polylines[i], after->polylines[i])) return false;
  return true;
}

std::size_t SetEntityDataCommand::approximate_bytes() const {
  return sizeof(*this) + core::approximate_bytes(new_data_) +
         (old_data_ ? core::approximate_bytes(*old_data_) : 0);
}

// ---- SetParameterCommand

SetParameterCommand::SetParameterCommand(EntityId target, std::string parameter, ParamValue value)
    : target_(target), parameter_(std::move(parameter)), new_value_(std::move(value)) {}

void SetParameterCommand::redo(Document& document) {
  ParamValues values = current_params(document, target_);
  if (!captured_) {
    auto it = values.all().find(parameter_);
    if (it != values.all().end()) old_value_ = it->second;
    captured_ = true;
  }
  values.set(parameter_, new_value_);
  store_params(document, target_, std::move(values));
}

void SetParameterCommand::undo(Document& document) {
  ParamValues values = current_params(document, target_);
  if (old_value_)
    values.set(parameter_, *old_value_);
  else
    values = without(values, parameter_);
  store_params(document, target_, std::move(values));
}

std::string SetParameterCommand::text() const { return "Set " + parameter_; }

bool SetParameterCommand::merge_with(const UndoCommand& next) {
  auto* other = dynamic_cast<const SetParameterCommand*>(&next);
  if (!other || other->target_ != target_ || other->parameter_ != parameter_) return false;
  new_value_ = other->new_value_;
  return true;
}

bool SetParameterCommand::is_obsolete() const {
  return captured_ && old_value_ && *old_value_ == new_value_;
}

// ---- SetFieldStressCommand

SetFieldStressCommand::SetFieldStressCommand(FieldStressSpec new_value)
    : new_value_(std::move(new_value)) {}

void SetFieldStressCommand::redo(Document& document) {
  if (!old_value_) old_value_ = document.settings().field_stress;
  document.set_field_stress(new_value_);
}

void SetFieldStressCommand::undo(Document& document) { document.set_field_stress(*old_value_); }

bool SetFieldStressCommand::merge_with(const UndoCommand& next) {
  auto* other = dynamic_cast<const SetFieldStressCommand*>(&next);
  if (!other) return false;
  new_value_ = other->new_value_;
  return true;
}

bool SetFieldStressCommand::is_obsolete() const { return old_value_ && *old_value_ == new_value_; }

// ---- SetMaterialCommand

SetMaterialCommand::SetMaterialCommand(MaterialSpec new_value) : new_value_(std::move(new_value)) {}

void SetMaterialCommand::redo(Document& document) {
  if (!old_value_) old_value_ = document.settings().material;
  document.set_material(new_value_);
}

void SetMaterialCommand::undo(Document& document) { document.set_material(*old_value_); }

bool SetMaterialCommand::merge_with(const UndoCommand& next) {
  auto* other = dynamic_cast<const SetMaterialCommand*>(&next);
  if (!other) return false;
  new_value_ = other->new_value_;
  return true;
}

bool SetMaterialCommand::is_obsolete() const { return old_value_ && *old_value_ == new_value_; }

// ---- SetVisualLayerCommand

SetVisualLayerCommand::SetVisualLayerCommand(EntityId layer, std::string text)
    : layer_(layer), text_(std::move(text)) {}

std::unique_ptr<SetVisualLayerCommand> SetVisualLayerCommand::visible(EntityId layer,
                                                                      bool visible) {
  std::unique_ptr<SetVisualLayerCommand> c(
      new SetVisualLayerCommand(layer, visible ? "Show layer" : "Hide layer"));
  c->visible_ = visible;
  return c;
}

std::unique_ptr<SetVisualLayerCommand> SetVisualLayerCommand::plugin(EntityId layer,
                                                                     std::string plugin) {
  std::unique_ptr<SetVisualLayerCommand> c(new SetVisualLayerCommand(layer, "Set visualizer"));
  c->plugin_ = std::move(plugin);
  return c;
}

void SetVisualLayerCommand::redo(Document& document) {
  const Entity& entity = document.at(layer_);
  auto* data = std::get_if<VisualLayerData>(&entity.data);
  if (!data) throw Error("'" + entity.name + "' is not a visual layer");
  if (!old_) old_ = *data;
  VisualLayerData updated = *data;
  if (visible_) updated.visible = *visible_;
  if (plugin_) updated.plugin = *plugin_;
  new_ = updated;
  document.set_data(layer_, std::move(updated));
}

void SetVisualLayerCommand::undo(Document& document) { document.set_data(layer_, *old_); }

bool SetVisualLayerCommand::merge_with(const UndoCommand& next) {
  auto* other = dynamic_cast<const SetVisualLayerCommand*>(&next);
  if (!other || other->layer_ != layer_ || other->visible_.has_value() != visible_.has_value())
    return false;
  visible_ = other->visible_;
  plugin_ = other->plugin_;
  new_ = other->new_;
  text_ = other->text_;
  return true;
}

bool SetVisualLayerCommand::is_obsolete() const {
  return old_ && new_ && same_visual(*old_, *new_);
}

}  // namespace adit::core
