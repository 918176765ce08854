// Edits of a polyline set as pure functions: each takes the set's data and
// returns the edited copy, or throws adit::Error naming the polyline and
// vertex when the edit is refused (the input is never changed). The undoable
// versions that push commands are in polyline_commands.h.
#pragma once

#include "core/document/entity.h"

#include <adit/geometry.h>

#include <cstddef>
#include <optional>
#include <string>

namespace adit::core {

// Fewest points a polyline may have: 3 when closed, else 2.
std::size_t minimum_points(bool closed);

// Typed coordinates, one point a line: "x y z" or "x, y, z" (commas,
// semicolons, tabs and spaces all separate). Blank lines and lines starting
// with '#' are skipped. Throws adit::Error "line N: ..." for a line without
// exactly three finite numbers, and an error giving the count when there are
// fewer than minimum_points(closed).
Polyline parse_polyline(const std::string& text, bool closed, const std::string& name = "");

// The polyline as text parse_polyline reads back (full double precision).
std::string polyline_text(const Polyline& polyline);

PolylineSetData with_polyline_added(PolylineSetData set, Polyline polyline);
PolylineSetData with_polyline_deleted(PolylineSetData set, std::size_t polyline);
PolylineSetData with_vertex_moved(PolylineSetData set, std::size_t polyline, std::size_t vertex, Vec3 to);
// Inserts after vertex `after`: at `at` when given, else at the midpoint of
// the segment that starts there (for the last vertex of an open polyline,
// one segment length beyond it, continuing the last segment).
PolylineSetData with_vertex_inserted(PolylineSetData set, std::size_t polyline, std::size_t after,
                                     std::optional<Vec3> at = std::nullopt);
// Refused when the polyline would keep fewer than minimum_points.
PolylineSetData with_vertex_deleted(PolylineSetData set, std::size_t polyline, std::size_t vertex);
// Refused when closing a polyline of fewer than 3 points.
PolylineSetData with_closed(PolylineSetData set, std::size_t polyline, bool closed);

}  // namespace adit::core
