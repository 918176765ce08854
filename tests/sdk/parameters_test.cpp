#include <adit/parameters.h>
#include <adit/plugin.h>

#include <catch2/catch.hpp>

TEST_CASE("parameter getters convert integers to reals and refuse other types") {
  adit::ParamValues values;
  values.set("size", 2.5);
  values.set("count", 3LL);
  values.set("smooth", true);
  values.set("mode", std::string("quadtree"));
  CHECK(values.real("size") == 2.5);
  CHECK(values.real("count") == 3.0);
  CHECK(values.integer("count") == 3);
  CHECK(values.boolean("smooth"));
  CHECK(values.text("mode") == "quadtree");
  CHECK_THROWS_WITH(values.real("mode"), "parameter 'mode' is not a number");
  CHECK_THROWS_WITH(values.integer("size"), "parameter 'size' is not an integer");
  CHECK_THROWS_WITH(values.real("missing"), "parameter 'missing' is missing");
}

TEST_CASE("the layout signature records the sizes of boundary types") {
  constexpr adit::LayoutSignature layout = adit::current_layout();
  CHECK(layout.slot[0] == sizeof(std::string));
  CHECK(layout.slot[4] == sizeof(adit::TriangleSurface));
}
