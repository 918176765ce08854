// STL. Binary when the size is exactly 84 + 50 * (triangle count in the
// header), whatever the first bytes say (many binary files start "solid");
// ASCII when the text starts with "solid"; otherwise the header count is
// checked against the size before anything is allocated.
#include "readers.h"
#include "text_source.h"

#include <adit/viz/vertex_welder.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

namespace adit::surface_io {

namespace {

constexpr std::size_t kHeaderBytes = 84, kFacetBytes = 50;

std::uint32_t read_u32(const char* p) {
  unsigned char b[4];
  std::memcpy(b, p, 4);
  return b[0] | (b[1] << 8) | (b[2] << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
}

float read_f32(const char* p) {
  std::uint32_t bits = read_u32(p);  // STL is little-endian whatever the host
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

// Adds a triangle to the surface unless welding made two corners the same.
bool add_triangle(viz::VertexWelder& welder, TriangleSurface& s, const Vec3 (&corner)[3]) {
  Triangle t{welder.add(corner[0]), welder.add(corner[1]), welder.add(corner[2])};
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return false;
  s.triangles.push_back(t);
  return true;
}

void warn_skipped(ImportedData& data, const std::string& label, std::size_t skipped) {
  if (skipped)
    data.warnings.push_back(label + ": skipped " + std::to_string(skipped) +
                            " triangles whose corners coincide");
}

ImportedData read_binary(const std::string& label, std::string_view bytes, Progress& progress) {
  const std::uint64_t count = read_u32(bytes.data() + 80);
  const std::uint64_t needed = kHeaderBytes + kFacetBytes * count;
  ImportedData data;
  if (needed > bytes.size())
    throw Error(label + ": binary STL header announces " + std::to_string(count) +
                " triangles (" + std::to_string(needed) + " bytes) but the file has " +
                std::to_string(bytes.size()) + " bytes");
  if (needed < bytes.size())
    data.warnings.push_back(label + ": " + std::to_string(bytes.size() - needed) +
                            " bytes after the last triangle ignored");
  if (count == 0) throw Error(label + ": binary STL holds no triangles");
  viz::VertexWelder welder;
  TriangleSurface surface;
  surface.triangles.reserve(count);
  std::size_t skipped = 0;
  for (std::uint64_t f = 0; f < count; ++f) {
    if ((f & 0xFFFF) == 0) {
      progress.check();
      progress.report(static_cast<double>(f) / count, "reading " + label);
    }
    const char* p = bytes.data() + kHeaderBytes + kFacetBytes * f + 12;  // skip the normal
    Vec3 corner[3];
    for (int k = 0; k < 3; ++k) {
      double c[3];
      for (int a = 0; a < 3; ++a) {
        c[a] = read_f32(p + 12 * k + 4 * a);
        if (!std::isfinite(c[a]))
          throw Error(label + ": triangle " + std::to_string(f + 1) + " (byte offset " +
                      std::to_string(p - bytes.data() + 12 * k + 4 * a) +
                      ") has a coordinate that is not a finite number");
      }
      corner[k] = {c[0], c[1], c[2]};
    }
    if (!add_triangle(welder, surface, corner)) ++skipped;
  }
  surface.vertices = welder.take_vertices();
  if (surface.triangles.empty()) throw Error(label + ": every triangle is degenerate");
  data.surfaces.push_back(std::move(surface));
  warn_skipped(data, label, skipped);
  return data;
}

std::string lower(std::string_view word) {
  std::string s(word);
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// ASCII: solid / facet normal / outer loop / vertex x3 / endloop / endfacet.
ImportedData read_ascii(const std::string& label, std::string_view bytes, Progress& progress) {
  TextSource src(label, bytes);
  ImportedData data;
  enum class State { OutsideSolid, InSolid, InFacet, InLoop, AfterLoop } state = State::OutsideSolid;
  viz::VertexWelder welder;
  TriangleSurface surface;
  Vec3 corner[3];
  int corners = 0;
  std::size_t skipped = 0;
  std::string_view line;
  auto expect = [&](bool ok, const char* what) {
    if (!ok) src.fail(std::string("expected ") + what);
  };
  while (src.next_line(line)) {
    if ((src.line_number() & 0xFFFF) == 0) {
      progress.check();
      progress.report(src.fraction(), "reading " + label);
    }
    auto words = split_words(trim(line));
    if (words.empty()) continue;
    std::string key = lower(words[0]);
    switch (state) {
      case State::OutsideSolid:
        expect(key == "solid", "'solid'");
        surface = TriangleSurface{};
        welder = viz::VertexWelder{};
        for (std::size_t k = 1; k < words.size(); ++k) {
          if (k > 1) surface.name += ' ';
          surface.name.append(words[k]);
        }
        state = State::InSolid;
        break;
      case State::InSolid:
        if (key == "endsolid") {
          surface.vertices = welder.take_vertices();
          if (!surface.triangles.empty()) data.surfaces.push_back(std::move(surface));
          state = State::OutsideSolid;
        } else {
          expect(key == "facet", "'facet' or 'endsolid'");
          state = State::InFacet;
        }
        break;
      case State::InFacet:
        expect(key == "outer" && words.size() >= 2 && lower(words[1]) == "loop", "'outer loop'");
        corners = 0;
        state = State::InLoop;
        break;
      case State::InLoop:
        if (key == "endloop") {
          if (corners != 3)
            src.fail("facet has " + std::to_string(corners) + " vertices, expected 3");
          if (!add_triangle(welder, surface, corner)) ++skipped;
          state = State::AfterLoop;
          break;
        }
        expect(key == "vertex", "'vertex' or 'endloop'");
        if (words.size() < 4) src.fail("vertex needs three coordinates");
        if (corners == 3) src.fail("facet has more than 3 vertices");
        corner[corners++] = {parse_finite(src, words[1], "x coordinate"),
                             parse_finite(src, words[2], "y coordinate"),
                             parse_finite(src, words[3], "z coordinate")};
        break;
      case State::AfterLoop:
        expect(key == "endfacet", "'endfacet'");
        state = State::InSolid;
        break;
    }
  }
  if (state != State::OutsideSolid) src.fail("file ends inside a solid (missing 'endsolid')");
  if (data.surfaces.empty()) throw Error(label + ": no triangles found");
  warn_skipped(data, label, skipped);
  return data;
}

bool starts_with_solid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  return lower(bytes.substr(i, 5)) == "solid";
}

}  // namespace

ImportedData read_stl(const std::string& label, std::string_view bytes, Progress& progress) {
  if (bytes.size() >= kHeaderBytes) {
    const std::uint64_t count = read_u32(bytes.data() + 80);
    if (kHeaderBytes + kFacetBytes * count == bytes.size()) return read_binary(label, bytes, progress);
  }
  if (starts_with_solid(bytes)) return read_ascii(label, bytes, progress);
  if (bytes.size() < kHeaderBytes)
    throw Error(label + ": too short for binary STL (" + std::to_string(bytes.size()) +
                " bytes) and not ASCII STL (no 'solid')");
  return read_binary(label, bytes, progress);
}

}  // namespace adit::surface_io
