#include "core/document/document.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::core;

namespace {
PolylineSetData one_line(double x) {
  return PolylineSetData{{Polyline{"l", "", {{0, 0, 0}, {x, 0, 0}}, false}}};
}
}  // namespace

TEST_CASE("entities get stable ids that are never reused", "[document]") {
  Document doc;
  const EntityId a = doc.add("a", one_line(1));
  const EntityId b = doc.add("b", one_line(2));
  CHECK(a != kNoEntity);
  CHECK(b != a);
  Entity removed = doc.remove(a);
  CHECK(removed.id == a);
  CHECK_FALSE(doc.contains(a));
  const EntityId c = doc.add("c", one_line(3));
  CHECK(c != a);
  CHECK(c != b);
  doc.restore(removed);
  CHECK(doc.at(a).name == "a");
  CHECK(doc.ids() == std::vector<EntityId>{a, b, c});  // back in creation order
  CHECK_THROWS_AS(doc.restore(doc.at(b)), Error);       // id in use
  Entity never{999, "x", one_line(1)};
  CHECK_THROWS_AS(doc.restore(never), Error);  // id never handed out
  CHECK_THROWS_AS(doc.remove(12345), Error);
  doc.clear();
  CHECK(doc.size() == 0);
  CHECK(doc.add("d", one_line(1)) > c);  // ids keep counting after clear
}

TEST_CASE("entity data keeps its kind", "[document]") {
  Document doc;
  const EntityId a = doc.add("a", one_line(1));
  CHECK(doc.at(a).kind() == EntityKind::PolylineSet);
  CHECK_THROWS_AS(doc.set_data(a, GridData{}), Error);
  doc.set_data(a, one_line(5));
  CHECK(std::get<PolylineSetData>(doc.at(a).data).polylines[0].points[1].x == 5);
}

TEST_CASE("which parts depend on a polyline set", "[document]") {
  Document doc;
  const EntityId contour = doc.add("contour", one_line(1));
  const EntityId path = doc.add("path", one_line(2));
  const EntityId other = doc.add("other", one_line(3));
  const EntityId tunnel = doc.add("tunnel", ExcavationData{});
  SurfacePartData extrude;
  extrude.excavation = tunnel;
  extrude.plugin = "adit.extrude";
  extrude.inputs = {PartInputRef{contour, {}}, PartInputRef{path, {}}};
  const EntityId p1 = doc.add("tube", extrude);
  SurfacePartData face;
  face.excavation = tunnel;
  face.plugin = "adit.facer";
  face.inputs = {PartInputRef{contour, {}}, PartInputRef{kNoEntity, Polyline{}}};
  const EntityId p2 = doc.add("end", face);
  CHECK(doc.parts_depending_on(contour) == std::vector<EntityId>{p1, p2});
  CHECK(doc.parts_depending_on(path) == std::vector<EntityId>{p1});
  CHECK(doc.parts_depending_on(other).empty());
  CHECK(doc.parts_depending_on(tunnel).empty());
}

TEST_CASE("names: lookup and unique suggestions", "[document]") {
  Document doc;
  doc.add("contour", one_line(1));
  doc.add("contour 2", one_line(1));
  CHECK(doc.unique_name(EntityKind::PolylineSet, "contour") == "contour 3");
  CHECK(doc.unique_name(EntityKind::Grid, "contour") == "contour");
  CHECK(doc.find_by_name(EntityKind::PolylineSet, "contour 2") != kNoEntity);
  CHECK(doc.find_by_name(EntityKind::Grid, "contour") == kNoEntity);
}

TEST_CASE("observers hear every change until they unsubscribe", "[document]") {
  Document doc;
  std::vector<DocumentChange::Kind> heard;
  std::vector<EntityId> ids;
  const int token = doc.subscribe([&](const DocumentChange& c) {
    heard.push_back(c.kind);
    ids.push_back(c.id);
  });
  const EntityId a = doc.add("a", one_line(1));
  doc.rename(a, "b");
  doc.set_data(a, one_line(2));
  MaterialSpec m;
  m.E = 1;
  doc.set_material(m);
  doc.remove(a);
  using K = DocumentChange::Kind;
  CHECK(heard == std::vector<K>{K::Added, K::Renamed, K::DataChanged, K::SettingsChanged, K::Removed});
  CHECK(ids == std::vector<EntityId>{a, a, a, kNoEntity, a});
  doc.unsubscribe(token);
  doc.add("c", one_line(1));
  CHECK(heard.size() == 5);
}
