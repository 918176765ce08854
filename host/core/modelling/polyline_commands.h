// Undoable polyline edits: each helper applies an edit of polyline_edits.h
// to a polyline set of the document and pushes it as one command on the
// undo stack. A refused edit throws adit::Error before anything is pushed.
#pragma once

#include "core/document/undo_stack.h"

#include <adit/geometry.h>

#include <cstddef>
#include <optional>
#include <string>

namespace adit::core {

// A new polyline set holding one polyline; returns its id.
EntityId add_polyline_set(UndoStack& stack, Document& document, const std::string& name, Polyline polyline);
void add_polyline(UndoStack& stack, Document& document, EntityId set, Polyline polyline);
void delete_polyline(UndoStack& stack, Document& document, EntityId set, std::size_t polyline);
// With `dragging`, repeated moves of the same set merge into one undo step
// until end_vertex_drag (a drag in the viewport or a drag field).
void move_vertex(UndoStack& stack, Document& document, EntityId set, std::size_t polyline, std::size_t vertex,
                 Vec3 to, bool dragging = false);
void end_vertex_drag(UndoStack& stack);
void insert_vertex(UndoStack& stack, Document& document, EntityId set, std::size_t polyline, std::size_t after,
                   std::optional<Vec3> at = std::nullopt);
void delete_vertex(UndoStack& stack, Document& document, EntityId set, std::size_t polyline, std::size_t vertex);
void toggle_closed(UndoStack& stack, Document& document, EntityId set, std::size_t polyline);

// The set's data; throws adit::Error when `set` is not a polyline set.
const PolylineSetData& polyline_set(const Document& document, EntityId set);

}  // namespace adit::core
