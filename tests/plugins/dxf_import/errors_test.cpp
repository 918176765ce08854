// Malformed and odd input: an adit::Error naming the file and entity, or a
// harmless result; never a crash, hang or unbounded memory.
#include "dxf_test_util.h"

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::dxf;
using namespace adit::dxf::test;

namespace {
std::string entities(const std::function<void(DxfText&)>& body) {
  DxfText t;
  t.pair(0, "SECTION").pair(2, "ENTITIES");
  body(t);
  t.pair(0, "ENDSEC").pair(0, "EOF");
  return t.str();
}
}  // namespace

TEST_CASE("files that are not DXF, empty and truncated drawings") {
  CHECK_THROWS_WITH(read_text("hello world\n"), "t.dxf: not a DXF drawing (no SECTION record)");
  CHECK_THROWS_WITH(read_text(""), "t.dxf: empty file");
  CHECK(read("ezdxf__Minimal_DXF_AC1009.dxf").polylines.empty());
  CHECK_NOTHROW(read("gdal__insert-too-many-errors.dxf"));
  // cut in the middle of a LINE record
  const std::string full = entities([](DxfText& t) { t.pair(0, "LINE").pair(8, "A").point(10, 0, 0, 0).point(11, 1, 1, 1); });
  for (std::size_t cut = 0; cut < full.size(); cut += 7) {
    INFO(cut);
    try {
      read_text(full.substr(0, cut));
    } catch (const Error&) {
      // refusing is fine; crashing is not
    }
  }
}

TEST_CASE("coordinates that overflow when placed are refused naming the entity and its line") {
  // dxflib reads "nan" as 0 and clamps 1e999 to the largest double, so
  // non-finite values arise from placement: 1e308 scaled by 10.
  DxfText t;
  t.pair(0, "SECTION").pair(2, "BLOCKS");
  t.pair(0, "BLOCK").pair(8, "0").pair(2, "BIG").pair(70, "0").point(10, 0, 0, 0).pair(3, "BIG");
  t.pair(0, "LINE").pair(5, "2A").pair(8, "Walls").point(10, 0, 0, 0).point(11, 1e308, 0, 0);
  t.pair(0, "ENDBLK").pair(8, "0").pair(0, "ENDSEC").pair(0, "SECTION").pair(2, "ENTITIES");
  t.pair(0, "INSERT").pair(8, "0").pair(2, "BIG").point(10, 0, 0, 0).pair(41, 10.0);
  t.pair(0, "ENDSEC").pair(0, "EOF");
  CHECK_THROWS_WITH(read_text(t.str()),
                    "t.dxf: LINE (handle 2A, layer Walls) at line 21: a coordinate overflows when placed (not a finite number)");
}

TEST_CASE("polyface indices out of range name the entity") {
  auto text = entities([](DxfText& t) {
    t.pair(0, "POLYLINE").pair(8, "M").pair(66, "1").point(10, 0, 0, 0).pair(70, "64").pair(71, "3").pair(72, "1");
    for (int k = 0; k < 3; ++k) t.pair(0, "VERTEX").pair(8, "M").point(10, k, k * k, 0).pair(70, "192");
    t.pair(0, "VERTEX").pair(8, "M").point(10, 0, 0, 0).pair(70, "128").pair(71, "1").pair(72, "2").pair(73, "9");
    t.pair(0, "SEQEND").pair(8, "M");
  });
  CHECK_THROWS_WITH(read_text(text), Catch::Contains("POLYLINE (layer M) at line 5: polyface face 1 index 9 out of range (3 vertices)"));
}

TEST_CASE("huge arrays and absurd tolerances stay bounded") {
  DxfText t;
  t.pair(0, "SECTION").pair(2, "BLOCKS");
  t.pair(0, "BLOCK").pair(8, "0").pair(2, "C").pair(70, "0").point(10, 0, 0, 0).pair(3, "C");
  t.pair(0, "CIRCLE").pair(8, "0").point(10, 0, 0, 0).pair(40, 1.0);
  t.pair(0, "ENDBLK").pair(8, "0").pair(0, "ENDSEC").pair(0, "SECTION").pair(2, "ENTITIES");
  t.pair(0, "INSERT").pair(8, "0").pair(2, "C").point(10, 0, 0, 0).pair(70, "30000").pair(71, "30000").pair(44, 3.0).pair(45, 3.0);
  t.pair(0, "ENDSEC").pair(0, "EOF");
  // 9e8 instances of a 23-point circle: the point budget or the instance
  // budget refuses it, whichever comes first
  CHECK_THROWS_WITH(read_text(t.str()), Catch::Contains("refused"));
  DxfReadOptions fine;
  fine.chord_tolerance_m = 1e-12;  // capped at max_arc_segments per arc
  auto circle = read_text(entities([](DxfText& c) { c.pair(0, "CIRCLE").pair(8, "0").point(10, 0, 0, 0).pair(40, 1e6); }), fine);
  CHECK(circle.polylines.at(0).points.size() == 1024);
  CHECK_THROWS_WITH(read_text(entities([](DxfText&) {}), DxfReadOptions{0.0}), Catch::Contains("chord_tolerance"));
}

TEST_CASE("an INSERT of a missing block is skipped with a warning") {
  auto data = read_text(entities([](DxfText& t) { t.pair(0, "INSERT").pair(8, "0").pair(2, "NOPE").point(10, 0, 0, 0); }));
  bool warned = false;
  for (const auto& w : data.warnings) warned = warned || w.find("no block 'NOPE'") != std::string::npos;
  CHECK(warned);
}
