// Every undoable polyline edit: undo restores the exact former state and
// redo the exact edited one; a vertex drag is one undo step.
#include "core/modelling/polyline_commands.h"

#include "core/modelling/polyline_edits.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <functional>

using namespace adit;
using namespace adit::core;

namespace {

bool same(const PolylineSetData& a, const PolylineSetData& b) {
  if (a.polylines.size() != b.polylines.size()) return false;
  for (std::size_t i = 0; i < a.polylines.size(); ++i) {
    const Polyline &p = a.polylines[i], &q = b.polylines[i];
    if (p.name != q.name || p.layer != q.layer || p.closed != q.closed || p.points != q.points) return false;
  }
  return true;
}

struct Fixture {
  Document document;
  UndoStack stack{document};
  EntityId set = kNoEntity;
  Fixture() {
    set = add_polyline_set(stack, document, "contour",
                           parse_polyline("0 0 0\n10 0 0\n10 10 0\n0 10 0\n", true, "square"));
  }
  const PolylineSetData& data() const { return polyline_set(document, set); }
};

// Runs the edit; one new undo step; undo and redo give back exact states.
void check_undoable(Fixture& f, const std::function<void()>& edit, const std::string& text) {
  const PolylineSetData before = f.data();
  const int steps = f.stack.count();
  edit();
  const PolylineSetData after = f.data();
  CHECK_FALSE(same(before, after));
  CHECK(f.stack.count() == steps + 1);
  CHECK(f.stack.undo_text() == text);
  f.stack.undo();
  CHECK(same(f.data(), before));
  f.stack.redo();
  CHECK(same(f.data(), after));
}

}  // namespace

TEST_CASE("each polyline edit is one undo step", "[modelling][polyline][undo]") {
  Fixture f;
  REQUIRE(f.data().polylines.size() == 1);
  check_undoable(f, [&] { move_vertex(f.stack, f.document, f.set, 0, 2, {12, 11, 0.5}); }, "Move vertex");
  check_undoable(f, [&] { insert_vertex(f.stack, f.document, f.set, 0, 0); }, "Insert vertex");
  CHECK(f.data().polylines[0].points[1] == Vec3{5, 0, 0});
  check_undoable(f, [&] { delete_vertex(f.stack, f.document, f.set, 0, 3); }, "Delete vertex");
  check_undoable(f, [&] { toggle_closed(f.stack, f.document, f.set, 0); }, "Open polyline");
  CHECK_FALSE(f.data().polylines[0].closed);
  check_undoable(f, [&] { add_polyline(f.stack, f.document, f.set, parse_polyline("0 0 5\n9 0 5\n", false)); },
                 "Add polyline");
  check_undoable(f, [&] { delete_polyline(f.stack, f.document, f.set, 0); }, "Delete polyline");

  // The new set itself: undo removes it, redo brings it back with its id.
  while (f.stack.can_undo()) f.stack.undo();
  CHECK_FALSE(f.document.contains(f.set));
  f.stack.redo();
  CHECK(f.data().polylines[0].points.size() == 4);
}

TEST_CASE("a refused edit pushes nothing and names the set", "[modelling][polyline][undo]") {
  Fixture f;
  delete_vertex(f.stack, f.document, f.set, 0, 0);  // 3 left
  const int steps = f.stack.count();
  CHECK_THROWS_WITH(delete_vertex(f.stack, f.document, f.set, 0, 0),
                    Catch::Matchers::Contains("contour") && Catch::Matchers::Contains("at least 3"));
  CHECK_THROWS_AS(move_vertex(f.stack, f.document, f.set, 0, 9, {0, 0, 0}), Error);
  CHECK(f.stack.count() == steps);
}

TEST_CASE("a vertex drag is one undo step", "[modelling][polyline][undo]") {
  Fixture f;
  const PolylineSetData before = f.data();
  for (int i = 1; i <= 20; ++i) move_vertex(f.stack, f.document, f.set, 0, 1, {10.0 + 0.1 * i, 0.2 * i, 0}, true);
  end_vertex_drag(f.stack);
  CHECK(f.data().polylines[0].points[1] == Vec3{12, 4, 0});
  CHECK(f.stack.count() == 2);  // the set's creation and the drag
  // The next drag is a step of its own.
  move_vertex(f.stack, f.document, f.set, 0, 1, {13, 4, 0}, true);
  end_vertex_drag(f.stack);
  CHECK(f.stack.count() == 3);
  f.stack.undo();
  f.stack.undo();
  CHECK(same(f.data(), before));
}
