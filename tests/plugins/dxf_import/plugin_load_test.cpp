// Loads the built DXF plugin as a host does and reads a drawing through it.
#include "dxf_test_util.h"
#include "loaded_plugin.h"

#include <catch2/catch.hpp>

using namespace adit;

TEST_CASE("the dxf_import plugin registers the DXF importer") {
  const test::LoadedPlugin plugin("dxf_import.so");
  CHECK(std::string(plugin.info().id) == "adit.dxf_import");
  REQUIRE(plugin.components().size() == 1);
  CHECK(plugin.components()[0].first == Kind::Importer);
  const auto component = plugin.create(0);
  auto* importer = dynamic_cast<Importer*>(component.get());
  REQUIRE(importer != nullptr);
  CHECK(importer->id() == "adit.importer.dxf");
  CHECK(importer->extensions() == std::vector<std::string>{".dxf"});
  SilentProgress progress;
  ParamValues params;
  params.set("axes", std::string("y x -z"));
  auto data = importer->read(dxf::test::data_path("subsurface__shafts_small.dxf"), params, progress);
  CHECK(data.surfaces.size() == 1);
  CHECK(data.length_unit == "m");
  CHECK_THROWS_AS(importer->read("/nonexistent.dxf", params, progress), Error);
  // The spline and ellipse code is in the plugin too, not only in the tests' static library.
  const auto curves = importer->read(dxf::test::data_path("splines.dxf"), ParamValues{}, progress);
  CHECK(curves.polylines.size() == 4);
}
