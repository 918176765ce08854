// Binary DXF (binary_dxf.h): every ASCII test drawing written as binary DXF
// by an independent writer here (two-byte group codes as R13+ writes them,
// one-byte codes as R12 does) reads back to identical entities; the real
// binary drawing from ezdxf reads; cut or corrupted binary input is refused
// naming the byte offset.
#include "binary_dxf.h"
#include "dxf_test_util.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>

using namespace adit;
using namespace adit::dxf;
using namespace adit::dxf::test;

namespace {

bool in(int code, int a, int b) {
  return code >= a && code <= b;
}

// The DXF reference's value types, written out again for the writer.
void put_value(std::string& out, int code, const std::string& text) {
  auto put = [&](auto value) {
    char bytes[sizeof value];
    std::memcpy(bytes, &value, sizeof value);  // little-endian machine
    out.append(bytes, sizeof value);
  };
  if (in(code, 10, 59) || in(code, 110, 149) || in(code, 210, 239) || in(code, 460, 469) ||
      in(code, 1010, 1059))
    put(std::stod(text));
  else if (in(code, 60, 79) || in(code, 170, 179) || in(code, 270, 289) || in(code, 370, 389) ||
           in(code, 400, 409) || in(code, 1060, 1070))
    put(static_cast<std::int16_t>(std::stol(text)));
  else if (in(code, 90, 99) || in(code, 420, 459) || code == 1071)
    put(static_cast<std::int32_t>(std::stoll(text)));
  else if (in(code, 160, 169))
    put(static_cast<std::int64_t>(std::stoll(text)));
  else if (in(code, 290, 299))
    out += static_cast<char>(std::stoi(text));
  else if (in(code, 310, 319) || code == 1004) {
    out += static_cast<char>(text.size() / 2);
    for (std::size_t i = 0; i + 1 < text.size(); i += 2)
      out += static_cast<char>(std::stoi(text.substr(i, 2), nullptr, 16));
  } else {
    out += text;
    out += '\0';
  }
}

// ASCII DXF text -> binary DXF bytes.
std::string to_binary(const std::string& ascii, bool one_byte_codes) {
  std::string out("AutoCAD Binary DXF\r\n\x1a\0", 22);
  std::istringstream lines(ascii);
  std::string code_line, value;
  while (std::getline(lines, code_line) && std::getline(lines, value)) {
    const int code = std::stoi(trimmed(code_line));
    if (!value.empty() && value.back() == '\r') value.pop_back();
    // Numbers lose their padding; strings (names, layers) keep theirs.
    if (code != 0 &&
        (in(code, 10, 179) || in(code, 210, 299) || in(code, 370, 469) || in(code, 1010, 1071)))
      value = trimmed(value);
    if (code == 0) value = trimmed(value);
    if (one_byte_codes && code < 255) {
      out += static_cast<char>(code);
    } else {
      if (one_byte_codes) out += static_cast<char>(255);
      out += static_cast<char>(code & 0xff);
      out += static_cast<char>(code >> 8);
    }
    put_value(out, code, value);
  }
  return out;
}

ImportedData read_bytes(const std::string& bytes) {
  SilentProgress progress;
  return read_dxf("b.dxf", bytes, {}, progress);
}

void require_same(const ImportedData& a, const ImportedData& b) {
  REQUIRE(a.polylines.size() == b.polylines.size());
  for (std::size_t i = 0; i < a.polylines.size(); ++i) {
    const Polyline &p = a.polylines[i], &q = b.polylines[i];
    CHECK(p.name == q.name);
    CHECK(p.layer == q.layer);
    CHECK(p.closed == q.closed);
    REQUIRE(p.points.size() == q.points.size());
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      CHECK(p.points[k].x == q.points[k].x);
      CHECK(p.points[k].y == q.points[k].y);
      CHECK(p.points[k].z == q.points[k].z);
    }
  }
  REQUIRE(a.surfaces.size() == b.surfaces.size());
  for (std::size_t i = 0; i < a.surfaces.size(); ++i) {
    CHECK(a.surfaces[i].layer == b.surfaces[i].layer);
    CHECK(a.surfaces[i].triangles == b.surfaces[i].triangles);
    REQUIRE(a.surfaces[i].vertices.size() == b.surfaces[i].vertices.size());
    for (std::size_t k = 0; k < a.surfaces[i].vertices.size(); ++k) {
      CHECK(a.surfaces[i].vertices[k].x == b.surfaces[i].vertices[k].x);
      CHECK(a.surfaces[i].vertices[k].z == b.surfaces[i].vertices[k].z);
    }
  }
}

}  // namespace

TEST_CASE("ASCII drawings written as binary DXF read to identical entities") {
  const char* drawings[] = {"gdal__3d.dxf",
                            "gdal__LWPOLYLINE-OCS.dxf",
                            "gdal__closed_polyline_with_bulge.dxf",
                            "gdal__block-insert-order.dxf",
                            "gdal__polyline_smooth.dxf",
                            "splines.dxf",
                            "ellipses.dxf",
                            "subsurface__shafts_small.dxf",
                            "ezdxf__POLI-ALL210_12.dxf"};
  for (const char* name : drawings) {
    INFO(name);
    const std::string ascii = viz::read_file_bytes(data_path(name));
    const ImportedData expected = read_text(ascii);
    REQUIRE((expected.polylines.size() + expected.surfaces.size()) > 0);
    for (bool one_byte : {false, true}) {
      INFO((one_byte ? "one-byte group codes" : "two-byte group codes"));
      const std::string binary = to_binary(ascii, one_byte);
      REQUIRE(is_binary_dxf(binary));
      require_same(read_bytes(binary), expected);
    }
  }
}

TEST_CASE("the binary drawing of ezdxf reads") {
  // An R2000 drawing whose only entity is a TEXT (nothing this importer
  // returns): it must read without error, every one of its 1332 groups (all
  // of its 11,564 bytes) taken, the header's $ACADVER AC1015 among them.
  const ImportedData data = read("ezdxf__bin_dxf_r2000.dxf");
  CHECK(data.polylines.empty());
  const std::string ascii =
      ascii_from_binary_dxf("r2000", viz::read_file_bytes(data_path("ezdxf__bin_dxf_r2000.dxf")));
  CHECK(std::count(ascii.begin(), ascii.end(), '\n') == 2 * 1332);
  CHECK(ascii.find("9\n$ACADVER\n1\nAC1015\n") != std::string::npos);
  CHECK(ascii.find("2\nENTITIES\n0\nTEXT\n") != std::string::npos);
  CHECK(ascii.substr(ascii.size() - 6) == "0\nEOF\n");
}

TEST_CASE("cut or corrupted binary DXF is refused naming the byte offset") {
  const std::string ascii = viz::read_file_bytes(data_path("gdal__closed_polyline_with_bulge.dxf"));
  const std::string binary = to_binary(ascii, false);
  // Cut inside the first double of the drawing (after "10" in HEADER or ENTITIES).
  const std::size_t ten = binary.find(std::string("\x0a\x00", 2), 22);
  REQUIRE(ten != std::string::npos);
  CHECK_THROWS_WITH(
      read_bytes(binary.substr(0, ten + 5)),
      "b.dxf: binary DXF: the file ends inside a double at byte offset " + std::to_string(ten));
  // A string without its terminating zero.
  CHECK_THROWS_WITH(read_bytes(binary.substr(0, 26)),
                    Catch::Contains("no terminating zero") && Catch::Contains("at byte offset 22"));
  // Group code 2000 does not exist: the second group (after 0 SECTION).
  std::string bad = binary;
  const std::size_t second = 22 + 2 + std::string("SECTION").size() + 1;
  bad[second] = char(2000 & 0xff);
  bad[second + 1] = char(2000 >> 8);
  CHECK_THROWS_WITH(read_bytes(bad),
                    "b.dxf: binary DXF: group code 2000 is not a DXF group code at byte offset " +
                        std::to_string(second));
  // Every cut: an error or a harmless result, never a crash.
  for (std::size_t cut = 22; cut < binary.size(); cut += 13) {
    try {
      read_bytes(binary.substr(0, cut));
    } catch (const Error&) {
    }
  }
}
