// Loads the built plugin the way a host does (dlopen, handshake record,
// registration) and reads an asset through the Importer interface.
#include "surface_test_util.h"

#include <adit/plugin.h>

#include <catch2/catch.hpp>

#include <dlfcn.h>

#include <memory>

using namespace adit;

namespace {
struct CollectingRegistrar : Registrar {
  std::vector<std::pair<Kind, Factory>> added;
  void add(Kind kind, Factory factory) override { added.emplace_back(kind, factory); }
};
}  // namespace

TEST_CASE("the surface_io plugin registers one importer that reads OBJ, STL and OFF") {
  const std::string path = std::string(ADIT_BUILD_PLUGIN_DIR) + "/surface_io.so";
  void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  REQUIRE(library != nullptr);
  auto* info = static_cast<const PluginInfo*>(dlsym(library, ADIT_PLUGIN_INFO_SYMBOL));
  REQUIRE(info != nullptr);
  CHECK(std::string(info->id) == "adit.surface-io");
  auto entry = reinterpret_cast<void (*)(Registrar&)>(dlsym(library, ADIT_PLUGIN_ENTRY_POINT));
  REQUIRE(entry != nullptr);
  CollectingRegistrar registrar;
  entry(registrar);
  REQUIRE(registrar.added.size() == 1);
  CHECK(registrar.added[0].first == Kind::Importer);
  {
    std::unique_ptr<Component> component(registrar.added[0].second());
    auto* importer = dynamic_cast<Importer*>(component.get());
    REQUIRE(importer != nullptr);
    CHECK(importer->id() == "surface-importer");
    CHECK(importer->extensions() == std::vector<std::string>{".obj", ".stl", ".off"});
    SilentProgress progress;
    ParamValues params;
    params.set("unit", std::string("mm"));
    auto data = importer->read(surface_io::test::asset("box.stl"), params, progress);
    REQUIRE(data.surfaces.size() == 1);
    CHECK(data.surfaces[0].vertices.size() == 42);
    CHECK(surface_io::test::signed_volume(data.surfaces[0]) == Approx(2e-9).epsilon(1e-12));
    CHECK_THROWS_AS(importer->read("/nonexistent/x.obj", params, progress), Error);
  }
  dlclose(library);
}
