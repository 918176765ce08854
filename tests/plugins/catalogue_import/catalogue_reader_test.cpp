// The catalogue reader on small hand-written files: delimiters, header
// names with units, depth positive down, split and ISO origin times, NaN
// cells and skipped rows counted, presets and named columns.
#include "catalogue_test_util.h"

#include <cmath>

using namespace adit;
using namespace adit::catalogue;
using namespace adit::catalogue::test;

TEST_CASE("a comma catalogue with split time and depth positive down") {
  const ImportedData data = read_text(
      "toc2me-like.csv",
      "EventID,Year,Month,Day,Hour,minute,second,Easting (m),Northing (m),TVD (m),MW,MWBB\n"
      "1,2016,10,26,3,15,35.882,484535,6023072,3613,-0.21,       NaN\n"
      "2,2016,12,31,23,59,59.5,484685.125,6023172.5,3917,-0.07,0.11\n");
  REQUIRE(data.point_sets.size() == 1);
  const PointSet& set = data.point_sets[0];
  REQUIRE(set.positions.size() == 2);
  CHECK(set.positions[0].x == 484535.0);
  CHECK(set.positions[0].y == 6023072.0);
  CHECK(set.positions[0].z == -3613.0);
  CHECK(set.positions[1].x == 484685.125);
  CHECK(set.positions[1].y == 6023172.5);
  const Field& time = attribute(data, "time");
  CHECK(time.unit == "s since 1970-01-01T00:00:00Z");
  CHECK(time.values[0] == Approx(utc_seconds(2016, 10, 26, 3, 15, 35.882)).margin(1e-6));
  CHECK(time.values[1] == Approx(utc_seconds(2016, 12, 31, 23, 59, 59.5)).margin(1e-6));
  CHECK(attribute(data, "magnitude").values == std::vector<double>{-0.21, -0.07});
  CHECK(std::isnan(attribute(data, "MWBB").values[0]));
  CHECK(attribute(data, "EventID").values == std::vector<double>{1, 2});
  CHECK_FALSE(set.attributes.find("Year"));  // time columns make "time", not attributes
  const std::string mapping = warning_starting(data, "mapped columns: ");
  CHECK_THAT(mapping, Catch::Contains("z <- -'TVD (m)' (depth positive down)") &&
                          Catch::Contains("magnitude <- 'MW'") &&
                          Catch::Contains("'Year' 'Month' 'Day'"));
  CHECK(warning_starting(data, "NaN cells: ") == "NaN cells: 'MWBB' 1");
}

TEST_CASE("delimiters are detected: semicolon, tab and whitespace read alike") {
  const std::string rows[] = {"x;y;z;time;mag", "10.5;20;-30;2020-01-02T03:04:05.25;1.5",
                              "11;21;-31;2020-01-02 03:04;2"};
  for (const auto& [name, separator] : {std::pair<const char*, const char*>{"semicolon", ";"},
                                        {"tab", "\t"},
                                        {"whitespace", "   "}}) {
    std::string text;
    for (std::string row : rows) {
      std::string out;
      for (char c : row) out += c == ';' ? std::string(separator) : std::string(1, c);
      if (std::string(name) == "whitespace") {  // an ISO time with a blank would split: use 'T'
        for (std::size_t p = out.find(" 03:04"); p != std::string::npos; p = out.find(" 03:04"))
          out[p] = 'T';
      }
      text += out + "\n";
    }
    INFO(name);
    const ImportedData data = read_text(std::string("delimited-") + name + ".csv", text);
    REQUIRE(data.point_sets.at(0).positions.size() == 2);
    CHECK(data.point_sets[0].positions[0].x == 10.5);
    CHECK(data.point_sets[0].positions[1].z == -31.0);
    CHECK(attribute(data, "time").values[0] ==
          Approx(utc_seconds(2020, 1, 2, 3, 4, 5.25)).margin(1e-6));
    CHECK(attribute(data, "time").values[1] ==
          Approx(utc_seconds(2020, 1, 2, 3, 4, 0)).margin(1e-6));
    CHECK_THAT(warning_starting(data, "mapped columns: "),
               Catch::Contains(std::string("(") + name + " delimited)"));
  }
}

TEST_CASE("header names are matched without case and units, energy in joules") {
  const ImportedData data = read_text(
      "names.csv",
      "Origin Time,EASTING [m],Northing (m),Elevation (m),Local_Magnitude,Energy (J),Type\n"
      "2021-03-04T05:06:07Z,1,2,3,0.5,1e6,blast\n");
  const PointSet& set = data.point_sets.at(0);
  CHECK(set.positions.at(0).z == 3.0);  // elevation: up
  CHECK(attribute(data, "energy").values == std::vector<double>{1e6});
  CHECK(attribute(data, "energy").unit == "J");
  CHECK(attribute(data, "magnitude").values == std::vector<double>{0.5});
  CHECK_FALSE(set.attributes.find("Type"));
  CHECK(warning_starting(data, "not numeric, not kept: ") == "not numeric, not kept: 'Type'");
}

TEST_CASE("columns named by parameters override detection, and z_positive sets the sign") {
  CatalogueOptions options;
  options.columns.names[static_cast<std::size_t>(Role::X)] = "e";
  options.columns.names[static_cast<std::size_t>(Role::Y)] = "n";
  options.columns.names[static_cast<std::size_t>(Role::Z)] = "level";
  options.columns.vertical = Vertical::Down;
  options.columns.names[static_cast<std::size_t>(Role::Magnitude)] = "M_L";
  const ImportedData data = read_text("named.csv", "e,n,level,x,M_L\n5,6,700,99,1.25\n", options);
  CHECK(data.point_sets.at(0).positions.at(0).x == 5.0);
  CHECK(data.point_sets[0].positions[0].z == -700.0);
  CHECK(attribute(data, "x").values == std::vector<double>{99});  // not a coordinate: an attribute
  CHECK(attribute(data, "magnitude").values == std::vector<double>{1.25});
}

TEST_CASE("presets name the columns of common layouts") {
  CatalogueOptions options;
  options.preset = "en_depth";
  const ImportedData data = read_text("preset.csv",
                                      "time,easting,northing,depth,magnitude,energy\n"
                                      "2019-06-01,100,200,300,1,2\n",
                                      options);
  CHECK(data.point_sets.at(0).positions.at(0).z == -300.0);
  CHECK(attribute(data, "time").values[0] == utc_seconds(2019, 6, 1, 0, 0, 0));
  options.preset = "no_such_layout";
  CHECK_THROWS_WITH(read_text("preset-bad.csv", "x,y,z\n1,2,3\n", options),
                    Catch::Contains("no_such_layout"));
}

TEST_CASE("rows without usable coordinates or time are skipped and counted with their lines") {
  const ImportedData data = read_text("skipped.csv",
                                      "x,y,z,time\n"
                                      "1,2,3,2020-01-01\n"
                                      "NaN,2,3,2020-01-01\n"
                                      "# a comment\n"
                                      "1,,3,2020-01-01\n"
                                      "1,2,3,\n"
                                      "4,5,6,2020-01-02\n");
  CHECK(data.point_sets.at(0).positions.size() == 2);
  CHECK(warning_starting(data, "skipped rows: ") ==
        "skipped rows: 3 (2 without usable coordinates: lines 3, 5; 1 without a usable origin "
        "time: line 6)");
  CHECK(warning_starting(data, "NaN cells: ") == "NaN cells: 'x' 1, 'y' 1, 'time' 1");
}

TEST_CASE("coordinates a million metres away keep their millimetres") {
  const ImportedData data = read_text("far.csv", "x,y,z\n1234567.891,6543210.123,-2345.678\n");
  const Vec3 p = data.point_sets.at(0).positions.at(0);
  CHECK(p.x == 1234567.891);
  CHECK(p.y == 6543210.123);
  CHECK(p.z == -2345.678);
  CHECK(std::abs(p.y - 6543210.0 - 0.123) < 1e-6);
}

TEST_CASE("energy from magnitude when asked and there is no energy column") {
  CatalogueOptions options;
  options.energy_from_magnitude = true;
  const ImportedData data = read_text("derived.csv", "x,y,z,magnitude\n0,0,0,2\n", options);
  CHECK(attribute(data, "energy").values[0] == Approx(std::pow(10.0, 7.8)));
}

TEST_CASE("a whitespace header keeps each unit with its name") {
  const ImportedData data = read_text("units.txt",
                                      "Easting (m)  Northing (m)  Depth [m]  Mw\n"
                                      "100.5  200.25  300  1.1\n");
  const Vec3 p = data.point_sets.at(0).positions.at(0);
  CHECK(p.x == 100.5);
  CHECK(p.y == 200.25);
  CHECK(p.z == -300.0);
  CHECK_THAT(warning_starting(data, "mapped columns: "), Catch::Contains("z <- -'Depth [m]'"));
}

TEST_CASE("coordinates in kilometres or feet become metres") {
  const ImportedData data = read_text("km.csv", "x (km),y (ft),z (m)\n1.5,1000,-2\n");
  const Vec3 p = data.point_sets.at(0).positions.at(0);
  CHECK(p.x == 1500.0);
  CHECK(p.y == Approx(304.8));
  CHECK(p.z == -2.0);
}
