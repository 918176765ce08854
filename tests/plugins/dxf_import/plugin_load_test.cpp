// Loads the built DXF plugin as a host does and reads a drawing through it.
#include "dxf_test_util.h"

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

TEST_CASE("the dxf_import plugin registers the DXF importer") {
  const std::string path = std::string(ADIT_BUILD_PLUGIN_DIR) + "/dxf_import.so";
  void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  REQUIRE(library != nullptr);
  auto* info = static_cast<const PluginInfo*>(dlsym(library, ADIT_PLUGIN_INFO_SYMBOL));
  REQUIRE(info != nullptr);
  CHECK(std::string(info->id) == "adit.dxf-import");
  auto entry = reinterpret_cast<void (*)(Registrar&)>(dlsym(library, ADIT_PLUGIN_ENTRY_POINT));
  REQUIRE(entry != nullptr);
  CollectingRegistrar registrar;
  entry(registrar);
  REQUIRE(registrar.added.size() == 1);
  {
    std::unique_ptr<Component> component(registrar.added[0].second());
    auto* importer = dynamic_cast<Importer*>(component.get());
    REQUIRE(importer != nullptr);
    CHECK(importer->id() == "dxf-importer");
    CHECK(importer->extensions() == std::vector<std::string>{".dxf"});
    SilentProgress progress;
    ParamValues params;
    params.set("axes", std::string("y x -z"));
    auto data = importer->read(dxf::test::data_path("subsurface__shafts_small.dxf"), params, progress);
    CHECK(data.surfaces.size() == 1);
    CHECK(data.length_unit == "m");
    CHECK_THROWS_AS(importer->read("/nonexistent.dxf", params, progress), Error);
  }
  dlclose(library);
}
