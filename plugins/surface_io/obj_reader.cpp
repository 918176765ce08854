// Wavefront OBJ. Vertices are global to the file; each group (g) or object
// (o) collects faces, and becomes a surface holding only the nodes it uses.
#include "polygon_faces.h"
#include "readers.h"
#include "text_source.h"

#include <limits>
#include <map>

namespace adit::surface_io {

namespace {

struct Group {
  std::string name;
  std::vector<Triangle> triangles;  // indices into the file's vertex list
};

// Resolves an OBJ face corner "7", "7/2", "7//3", "-1/..." to a 0-based index.
std::uint32_t corner_index(const TextSource& src, std::string_view word, std::size_t vertex_count) {
  std::string_view first = word.substr(0, word.find('/'));
  long long i = parse_integer(src, first, "face index");
  long long resolved = i > 0 ? i - 1 : static_cast<long long>(vertex_count) + i;
  if (i == 0 || resolved < 0 || resolved >= static_cast<long long>(vertex_count))
    src.fail("face index " + std::to_string(i) + " out of range (" +
             std::to_string(vertex_count) + " vertices)");
  return static_cast<std::uint32_t>(resolved);
}

// Joins lines ending in a backslash (OBJ line continuation).
bool next_logical_line(TextSource& src, std::string& joined) {
  std::string_view line;
  if (!src.next_line(line)) return false;
  joined.assign(line);
  while (!joined.empty() && joined.back() == '\\') {
    joined.pop_back();
    if (!src.next_line(line)) break;
    joined.push_back(' ');
    joined.append(line);
  }
  return true;
}

TriangleSurface compact(const Group& group, const std::vector<Vec3>& vertices) {
  TriangleSurface s;
  s.name = group.name;
  std::vector<std::uint32_t> remap(vertices.size(), std::numeric_limits<std::uint32_t>::max());
  s.triangles.reserve(group.triangles.size());
  for (const Triangle& t : group.triangles) {
    Triangle local{};
    for (int k = 0; k < 3; ++k) {
      std::uint32_t& r = remap[t[k]];
      if (r == std::numeric_limits<std::uint32_t>::max()) {
        r = static_cast<std::uint32_t>(s.vertices.size());
        s.vertices.push_back(vertices[t[k]]);
      }
      local[k] = r;
    }
    s.triangles.push_back(local);
  }
  return s;
}

}  // namespace

ImportedData read_obj(const std::string& label, std::string_view bytes, Progress& progress) {
  TextSource src(label, bytes);
  std::vector<Vec3> vertices;
  std::vector<Group> groups(1);  // faces before any g / o go to an unnamed group
  std::map<std::string, std::size_t> group_of_name{{"", 0}};
  std::size_t current = 0;
  std::size_t skipped = 0, unknown_records = 0, first_unknown_line = 0;
  std::string line;
  std::vector<std::uint32_t> polygon;
  while (next_logical_line(src, line)) {
    if ((src.line_number() & 0xFFFF) == 0) {
      progress.check();
      progress.report(src.fraction(), "reading " + label);
    }
    std::string_view content = strip_comment(line, '#');
    if (content.empty()) continue;
    auto words = split_words(content);
    std::string_view key = words[0];
    if (key == "v") {
      if (words.size() < 4) src.fail("vertex needs three coordinates");
      vertices.push_back({parse_finite(src, words[1], "x coordinate"),
                          parse_finite(src, words[2], "y coordinate"),
                          parse_finite(src, words[3], "z coordinate")});
      if (vertices.size() > std::numeric_limits<std::uint32_t>::max())
        src.fail("too many vertices");
    } else if (key == "f" || key == "fo") {
      if (words.size() < 4)
        src.fail("face needs at least three corners, has " + std::to_string(words.size() - 1));
      polygon.clear();
      for (std::size_t k = 1; k < words.size(); ++k)
        polygon.push_back(corner_index(src, words[k], vertices.size()));
      skipped += fan_triangulate(polygon, groups[current].triangles);
    } else if (key == "g" || key == "o") {
      std::string name;
      for (std::size_t k = 1; k < words.size(); ++k) {
        if (k > 1) name += ' ';
        name.append(words[k]);
      }
      // A repeated name continues that surface; surfaces keep first-seen order.
      auto [it, inserted] = group_of_name.try_emplace(name, groups.size());
      if (inserted) groups.push_back(Group{name, {}});
      current = it->second;
    } else if (key == "vt" || key == "vn" || key == "vp" || key == "s" || key == "usemtl" ||
               key == "mtllib" || key == "l" || key == "p") {
      // texture, normal, material, line and point data: not surface geometry
    } else {
      if (unknown_records == 0) first_unknown_line = src.line_number();
      ++unknown_records;
    }
  }
  ImportedData data;
  for (const Group& g : groups)
    if (!g.triangles.empty()) data.surfaces.push_back(compact(g, vertices));
  if (data.surfaces.empty()) throw Error(label + ": no faces found");
  if (skipped)
    data.warnings.push_back(label + ": skipped " + std::to_string(skipped) +
                            " triangles with a repeated node");
  if (unknown_records)
    data.warnings.push_back(label + ":" + std::to_string(first_unknown_line) + ": ignored " +
                            std::to_string(unknown_records) + " records of unsupported kinds");
  return data;
}

}  // namespace adit::surface_io
