// OFF (Geomview): header keyword, counts "nv nf ne", nv vertex lines, nf
// face lines "n i0 ... i(n-1) [colour]". Counts are checked against the file
// size before anything is reserved, so a forged header cannot exhaust memory.
#include "polygon_faces.h"
#include "readers.h"
#include "text_source.h"

namespace adit::surface_io {

namespace {

// Next line with content (comments after '#' removed).
bool next_content(TextSource& src, std::vector<std::string_view>& words) {
  std::string_view line;
  while (src.next_line(line)) {
    words = split_words(strip_comment(line, '#'));
    if (!words.empty()) return true;
  }
  return false;
}

bool is_off_keyword(std::string_view word) {
  if (word.size() < 3 || word.substr(word.size() - 3) != "OFF") return false;
  for (char c : word.substr(0, word.size() - 3))
    if (c != 'S' && c != 'T' && c != 'C' && c != 'N') return false;  // 4OFF / nOFF: not 3-D
  return true;
}

}  // namespace

ImportedData read_off(const std::string& label, std::string_view bytes, Progress& progress) {
  TextSource src(label, bytes);
  std::vector<std::string_view> words;
  if (!next_content(src, words)) throw Error(label + ": empty file");
  if (!is_off_keyword(words[0])) src.fail("expected the OFF keyword, found '" + std::string(words[0].substr(0, 20)) + "'");
  if (words.size() > 1 && words[1] == "BINARY") src.fail("binary OFF is not supported");
  words.erase(words.begin());
  if (words.empty() && !next_content(src, words)) src.fail("missing vertex and face counts");
  if (words.size() < 2) src.fail("expected vertex and face counts");
  long long nv = parse_integer(src, words[0], "vertex count");
  long long nf = parse_integer(src, words[1], "face count");
  // The shortest vertex line is "0 0 0\n" (6 bytes), the shortest face "3 0 1 2\n" (8).
  const long long available = static_cast<long long>(bytes.size());
  if (nv < 3 || nf < 1 || nv > available / 6 || nf > available / 8 ||
      6 * nv + 8 * nf > available)
    src.fail("counts " + std::to_string(nv) + " vertices, " + std::to_string(nf) +
             " faces do not fit a file of " + std::to_string(bytes.size()) + " bytes");
  TriangleSurface surface;
  surface.vertices.reserve(static_cast<std::size_t>(nv));
  for (long long i = 0; i < nv; ++i) {
    if (!next_content(src, words))
      throw Error(label + ": file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    if (words.size() < 3) src.fail("vertex needs three coordinates");
    surface.vertices.push_back({parse_finite(src, words[0], "x coordinate"),
                                parse_finite(src, words[1], "y coordinate"),
                                parse_finite(src, words[2], "z coordinate")});
  }
  progress.check();
  std::size_t skipped = 0;
  std::vector<std::uint32_t> polygon;
  for (long long f = 0; f < nf; ++f) {
    if ((f & 0xFFFF) == 0) {
      progress.check();
      progress.report(src.fraction(), "reading " + label);
    }
    if (!next_content(src, words))
      throw Error(label + ": file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    long long n = parse_integer(src, words[0], "corner count");
    if (n < 3 || n + 1 > static_cast<long long>(words.size()))
      src.fail("face announces " + std::to_string(n) + " corners, line holds " +
               std::to_string(words.size() - 1) + " numbers");
    polygon.clear();
    for (long long k = 1; k <= n; ++k) {
      long long index = parse_integer(src, words[k], "face index");
      if (index < 0 || index >= nv)
        src.fail("face index " + std::to_string(index) + " out of range (" + std::to_string(nv) + " vertices)");
      polygon.push_back(static_cast<std::uint32_t>(index));
    }
    skipped += fan_triangulate(polygon, surface.triangles);
  }
  ImportedData data;
  if (surface.triangles.empty()) throw Error(label + ": no non-degenerate faces");
  if (skipped)
    data.warnings.push_back(label + ": skipped " + std::to_string(skipped) +
                            " triangles with a repeated node");
  data.surfaces.push_back(std::move(surface));
  return data;
}

}  // namespace adit::surface_io
