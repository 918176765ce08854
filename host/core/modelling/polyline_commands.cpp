#include "core/modelling/polyline_commands.h"

#include "core/document/commands.h"
#include "core/modelling/polyline_edits.h"

#include <adit/error.h>

namespace adit::core {
namespace {

// Runs the pure edit (which may refuse) and pushes the result.
template <class Edit>
void push_edit(UndoStack& stack, Document& document, EntityId set, const std::string& text, Edit edit,
               bool merge = false) {
  const PolylineSetData& current = polyline_set(document, set);
  try {
    PolylineSetData edited = edit(current);
    stack.push(std::make_unique<SetEntityDataCommand>(set, std::move(edited), text, merge));
  } catch (const Error& e) {
    throw Error("polyline set '" + document.at(set).name + "': " + e.what());
  }
}

}  // namespace

const PolylineSetData& polyline_set(const Document& document, EntityId set) {
  const Entity& entity = document.at(set);
  const auto* data = std::get_if<PolylineSetData>(&entity.data);
  if (!data) throw Error("'" + entity.name + "' is a " + entity_kind_name(entity.kind()) + ", not a polyline set");
  return *data;
}

EntityId add_polyline_set(UndoStack& stack, Document& document, const std::string& name, Polyline polyline) {
  PolylineSetData data = with_polyline_added({}, std::move(polyline));
  auto command = std::make_unique<AddEntityCommand>(document.unique_name(EntityKind::PolylineSet, name),
                                                    std::move(data));
  AddEntityCommand* added = command.get();
  stack.push(std::move(command));
  return added->id();
}

void add_polyline(UndoStack& stack, Document& document, EntityId set, Polyline polyline) {
  push_edit(stack, document, set, "Add polyline",
            [&](const PolylineSetData& d) { return with_polyline_added(d, polyline); });
}

void delete_polyline(UndoStack& stack, Document& document, EntityId set, std::size_t polyline) {
  push_edit(stack, document, set, "Delete polyline",
            [&](const PolylineSetData& d) { return with_polyline_deleted(d, polyline); });
}

void move_vertex(UndoStack& stack, Document& document, EntityId set, std::size_t polyline, std::size_t vertex,
                 Vec3 to, bool dragging) {
  push_edit(
      stack, document, set, "Move vertex",
      [&](const PolylineSetData& d) { return with_vertex_moved(d, polyline, vertex, to); }, dragging);
}

void end_vertex_drag(UndoStack& stack) { stack.break_merge(); }

void insert_vertex(UndoStack& stack, Document& document, EntityId set, std::size_t polyline, std::size_t after,
                   std::optional<Vec3> at) {
  push_edit(stack, document, set, "Insert vertex",
            [&](const PolylineSetData& d) { return with_vertex_inserted(d, polyline, after, at); });
}

void delete_vertex(UndoStack& stack, Document& document, EntityId set, std::size_t polyline, std::size_t vertex) {
  push_edit(stack, document, set, "Delete vertex",
            [&](const PolylineSetData& d) { return with_vertex_deleted(d, polyline, vertex); });
}

void toggle_closed(UndoStack& stack, Document& document, EntityId set, std::size_t polyline) {
  const PolylineSetData& current = polyline_set(document, set);
  const bool closed = polyline < current.polylines.size() && current.polylines[polyline].closed;
  push_edit(stack, document, set, closed ? "Open polyline" : "Close polyline",
            [&](const PolylineSetData& d) { return with_closed(d, polyline, !closed); });
}

}  // namespace adit::core
