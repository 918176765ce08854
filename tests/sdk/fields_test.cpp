#include <adit/fields.h>
#include <adit/grid.h>

#include <catch2/catch.hpp>

TEST_CASE("a field set replaces a field of the same name") {
  adit::FieldSet set;
  set.set({"sigma1", adit::FieldKind::Scalar, "MPa", {1, 2, 3}});
  set.set({"stress", adit::FieldKind::SymTensor, "MPa", std::vector<double>(12, 0.0)});
  set.set({"sigma1", adit::FieldKind::Scalar, "MPa", {4, 5}});
  REQUIRE(set.fields.size() == 2);
  CHECK(set.find("sigma1")->values == std::vector<double>{4, 5});
  CHECK(set.find("stress")->size() == 2);
  CHECK(set.find("absent") == nullptr);
}

TEST_CASE("grid points are x-fastest") {
  adit::Grid3D grid;
  grid.origin = {10, 20, 30};
  grid.spacing = {1, 2, 4};
  grid.dims = {3, 4, 5};
  CHECK(grid.point_count() == 60);
  CHECK(grid.index(1, 0, 0) == 1);
  CHECK(grid.index(0, 1, 0) == 3);
  CHECK(grid.index(0, 0, 1) == 12);
  adit::Vec3 p = grid.point(2, 3, 4);
  CHECK(p.x == 12);
  CHECK(p.y == 26);
  CHECK(p.z == 46);
}
