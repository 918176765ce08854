// The built plugin: its handshake names, its parameters, and a read through
// it with column parameters as a model's datasets entry passes them.
#include "catalogue_test_util.h"
#include "loaded_plugin.h"

#include <adit/importer.h>

using namespace adit;
using namespace adit::catalogue::test;

TEST_CASE("the catalogue plugin registers one importer for .csv and .tsv") {
  adit::test::LoadedPlugin plugin("catalogue_import.so");
  CHECK(std::string(plugin.info().id) == "adit.catalogue_import");
  REQUIRE(plugin.components().size() == 1);
  CHECK(plugin.components()[0].first == Kind::Importer);
  auto component = plugin.create(0);
  auto* importer = dynamic_cast<Importer*>(component.get());
  REQUIRE(importer);
  CHECK(importer->id() == "adit.importer.catalogue_csv");
  CHECK(importer->extensions() == std::vector<std::string>{".csv", ".tsv"});

  const std::string path =
      write_text("plugin-read.csv", "E;N;Z;Mag\n1000000.25;6000000.5;120;1.5\n");
  ParamValues params;
  params.set("delimiter", std::string("semicolon"));
  params.set("x_column", std::string("E"));
  params.set("y_column", std::string("N"));
  params.set("z_positive", std::string("down"));
  SilentProgress progress;
  const ImportedData data = importer->read(path, params, progress);
  const Vec3 p = data.point_sets.at(0).positions.at(0);
  CHECK(p.x == 1000000.25);
  CHECK(p.y == 6000000.5);
  CHECK(p.z == -120.0);
  CHECK(data.point_sets[0].attributes.find("magnitude"));

  params.set("magnitude_column", std::string("Mw"));
  CHECK_THROWS_WITH(importer->read(path, params, progress),
                    Catch::Contains("plugin-read.csv:1: no column 'Mw'"));
}
