// Loads the built plugin the way a host does (dlopen, handshake record,
// registration) and reads an asset through the Importer interface.
#include "loaded_plugin.h"
#include "surface_test_util.h"

#include <catch2/catch.hpp>

using namespace adit;

TEST_CASE("the surface_io plugin registers one importer that reads OBJ, STL and OFF") {
  const test::LoadedPlugin plugin("surface_io.so");
  CHECK(std::string(plugin.info().id) == "adit.surface_io");
  REQUIRE(plugin.components().size() == 1);
  CHECK(plugin.components()[0].first == Kind::Importer);
  const auto component = plugin.create(0);
  auto* importer = dynamic_cast<Importer*>(component.get());
  REQUIRE(importer != nullptr);
  CHECK(importer->id() == "adit.importer.surface");
  CHECK(importer->extensions() == std::vector<std::string>{".obj", ".stl", ".off"});
  SilentProgress progress;
  ParamValues params;
  params.set("unit", std::string("mm"));
  auto data = importer->read(surface_io::test::asset("box.stl"), params, progress);
  REQUIRE(data.surfaces.size() == 1);
  CHECK(data.surfaces[0].vertices.size() == 42);
  CHECK(surface_io::test::signed_volume(data.surfaces[0]) == Approx(2e-9).epsilon(1e-12));
  CHECK_THROWS_AS(importer->read("/nonexistent/x.obj", params, progress), Error);
  // The direction form of the axes parameter reaches the plugin's parser.
  params.set("axes", std::string("north,east,down"));
  CHECK(importer->read(surface_io::test::asset("box.stl"), params, progress).surfaces.size() == 1);
}
