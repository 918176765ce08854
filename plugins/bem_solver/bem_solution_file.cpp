#include "bem_solution_file.h"

#include <adit/error.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <type_traits>

namespace adit::bem {
namespace {

using json = nlohmann::json;

bool little_endian() {
  const std::uint16_t one = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

template <class T>
json blob(const T* values, std::size_t count) {
  static_assert(std::is_trivially_copyable_v<T>);
  std::vector<std::uint8_t> bytes(count * sizeof(T));
  if (count) std::memcpy(bytes.data(), values, bytes.size());
  return json::binary(std::move(bytes));
}

std::vector<double> flat(const std::vector<Vec3>& points) {
  std::vector<double> out;
  out.reserve(3 * points.size());
  for (const Vec3& p : points) out.insert(out.end(), {p.x, p.y, p.z});
  return out;
}

template <std::size_t N>
json sym_blob(const std::vector<std::array<Sym, N>>& values) {
  std::vector<double> out;
  out.reserve(values.size() * N * 6);
  for (const auto& item : values)
    for (const Sym& s : item) out.insert(out.end(), s.begin(), s.end());
  return blob(out.data(), out.size());
}

// Reads values from the file, refusing what does not fit.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(path_ + ": not a usable BEM solution file: " + what);
  }

  const json& at(const json& object, const char* key) const {
    if (!object.is_object() || !object.contains(key)) fail(std::string("'") + key + "' is missing");
    return object.at(key);
  }

  template <class T>
  T number(const json& object, const char* key) const {
    const json& value = at(object, key);
    if (!value.is_number()) fail(std::string("'") + key + "' is not a number");
    return value.get<T>();
  }

  std::string text(const json& object, const char* key) const {
    const json& value = at(object, key);
    if (!value.is_string()) fail(std::string("'") + key + "' is not text");
    return value.get<std::string>();
  }

  // `count` items of T; count 0 takes whatever whole number of items is there.
  template <class T>
  std::vector<T> items(const json& object, const char* key, std::size_t count) const {
    const json& value = at(object, key);
    if (!value.is_binary()) fail(std::string("'") + key + "' is not a binary array");
    const auto& bytes = value.get_binary();
    if (bytes.size() % sizeof(T) != 0 || (count && bytes.size() != count * sizeof(T)))
      fail(std::string("'") + key + "' holds " + std::to_string(bytes.size()) +
           " bytes, expected " +
           (count ? std::to_string(count * sizeof(T))
                  : "a multiple of " + std::to_string(sizeof(T))));
    std::vector<T> out(bytes.size() / sizeof(T));
    if (!out.empty()) std::memcpy(out.data(), bytes.data(), bytes.size());
    return out;
  }

 private:
  std::string path_;
};

template <std::size_t N>
std::vector<std::array<Sym, N>> unflatten_syms(const std::vector<double>& values) {
  std::vector<std::array<Sym, N>> out(values.size() / (N * 6));
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t k = 0; k < N; ++k)
      for (int q = 0; q < 6; ++q) out[i][k][q] = values[(i * N + k) * 6 + q];
  return out;
}

}  // namespace

void write_solution_file(const std::string& path, const SolutionData& data) {
  json surfaces = json::array();
  for (const TriangleSurface& s : data.surfaces) {
    const std::vector<double> vertices = flat(s.vertices);
    surfaces.push_back({{"name", s.name},
                        {"layer", s.layer},
                        {"vertices", blob(vertices.data(), vertices.size())},
                        {"triangles", blob(s.triangles.data(), s.triangles.size())}});
  }
  const QuadratureSettings& q = data.evaluation.quadrature;
  const CompressedFigures& c = data.compressed;
  const json file = {
      {"format", kSolutionFormat},
      {"version", kSolutionFormatVersion},
      {"little_endian", little_endian()},
      {"surfaces", surfaces},
      {"material", {{"E", data.elastic.E}, {"nu", data.elastic.nu}}},
      {"evaluation",
       {{"singular_points", q.singular_points},
        {"near_ratio", q.near_ratio},
        {"mid_ratio", q.mid_ratio},
        {"far_ratio", q.far_ratio},
        {"max_depth", q.max_depth},
        {"blend_fraction", data.evaluation.blend_fraction},
        {"method", static_cast<int>(data.evaluation.method)},
        {"tolerance", data.evaluation.tolerance}}},
      {"displacements", blob(data.displacements.values.data(), data.displacements.values.size())},
      {"wall_elements", sym_blob(data.wall.element)},
      {"wall_nodes", sym_blob(data.wall.node)},
      {"stats",
       {{"nodes", data.stats.nodes},
        {"elements", data.stats.elements},
        {"iterations", data.stats.iterations},
        {"residual", data.stats.residual},
        {"assembly_seconds", data.stats.assembly_seconds},
        {"solve_seconds", data.stats.solve_seconds},
        {"method", data.stats.method}}},
      {"compressed",
       {{"matrix_bytes", c.matrix_bytes},
        {"dense_bytes", c.dense_bytes},
        {"mean_rank", c.mean_rank},
        {"max_rank", c.max_rank},
        {"low_rank_blocks", c.low_rank_blocks},
        {"dense_blocks", c.dense_blocks},
        {"assembly_seconds", c.assembly_seconds},
        {"solve_seconds", c.solve_seconds},
        {"estimated_bytes", c.estimated_bytes}}}};
  const std::vector<std::uint8_t> bytes = json::to_cbor(file);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw Error(path + ": cannot write the BEM solution file");
}

SolutionData read_solution_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the BEM solution file");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  const Reader r(path);
  json file;
  try {
    file = json::from_cbor(bytes);
  } catch (const json::exception& e) {
    r.fail(std::string("damaged or truncated (") + e.what() + ")");
  }
  if (!file.is_object() || !file.contains("format") || file["format"] != kSolutionFormat)
    r.fail(std::string("not a '") + kSolutionFormat + "' file");
  const int version = r.number<int>(file, "version");
  if (version > kSolutionFormatVersion)
    r.fail("version " + std::to_string(version) + " is newer than this solver reads (" +
           std::to_string(kSolutionFormatVersion) + ")");
  if (!r.at(file, "little_endian").is_boolean() ||
      file["little_endian"].get<bool>() != little_endian())
    r.fail("written with another byte order");

  SolutionData data;
  const json& surfaces = r.at(file, "surfaces");
  if (!surfaces.is_array() || surfaces.empty()) r.fail("'surfaces' is not a list of surfaces");
  for (const json& s : surfaces) {
    TriangleSurface surface;
    surface.name = r.text(s, "name");
    surface.layer = r.text(s, "layer");
    const std::vector<double> v = r.items<double>(s, "vertices", 0);
    if (v.size() % 3) r.fail("surface '" + surface.name + "': vertex coordinates are not triples");
    for (std::size_t i = 0; i < v.size(); i += 3)
      surface.vertices.push_back({v[i], v[i + 1], v[i + 2]});
    surface.triangles = r.items<Triangle>(s, "triangles", 0);
    data.surfaces.push_back(std::move(surface));
  }
  try {
    data.mesh = build_boundary_mesh(data.surfaces);
  } catch (const Error& e) {
    r.fail(std::string("its surfaces are not a boundary mesh (") + e.what() + ")");
  }
  const std::size_t nodes = data.mesh.nodes.size(), elements = data.mesh.elements.size();

  const json& material = r.at(file, "material");
  data.elastic =
      ElasticConstants(r.number<double>(material, "E"), r.number<double>(material, "nu"));
  const json& ev = r.at(file, "evaluation");
  data.evaluation.quadrature = make_quadrature_settings(
      r.number<int>(ev, "singular_points"), r.number<double>(ev, "near_ratio"),
      r.number<double>(ev, "mid_ratio"), r.number<double>(ev, "far_ratio"));
  data.evaluation.quadrature.max_depth = r.number<int>(ev, "max_depth");
  data.evaluation.blend_fraction = r.number<double>(ev, "blend_fraction");
  const int method = r.number<int>(ev, "method");
  if (method < 0 || method > static_cast<int>(FieldMethod::Fast))
    r.fail("unknown field evaluation method");
  data.evaluation.method = static_cast<FieldMethod>(method);
  data.evaluation.tolerance = r.number<double>(ev, "tolerance");

  data.displacements.values = r.items<double>(file, "displacements", 3 * nodes * kBasisCount);
  data.wall.element = unflatten_syms<kBasisCount>(
      r.items<double>(file, "wall_elements", elements * kBasisCount * 6));
  data.wall.node =
      unflatten_syms<kBasisCount>(r.items<double>(file, "wall_nodes", nodes * kBasisCount * 6));

  const json& st = r.at(file, "stats");
  data.stats.nodes = r.number<std::size_t>(st, "nodes");
  data.stats.elements = r.number<std::size_t>(st, "elements");
  if (data.stats.nodes != nodes || data.stats.elements != elements)
    r.fail("its figures say " + std::to_string(data.stats.nodes) + " nodes and " +
           std::to_string(data.stats.elements) + " elements, its surfaces have " +
           std::to_string(nodes) + " and " + std::to_string(elements));
  data.stats.iterations = r.number<int>(st, "iterations");
  data.stats.residual = r.number<double>(st, "residual");
  data.stats.assembly_seconds = r.number<double>(st, "assembly_seconds");
  data.stats.solve_seconds = r.number<double>(st, "solve_seconds");
  data.stats.method = r.text(st, "method");

  const json& c = r.at(file, "compressed");
  data.compressed.matrix_bytes = r.number<double>(c, "matrix_bytes");
  data.compressed.dense_bytes = r.number<double>(c, "dense_bytes");
  data.compressed.mean_rank = r.number<double>(c, "mean_rank");
  data.compressed.max_rank = r.number<int>(c, "max_rank");
  data.compressed.low_rank_blocks = r.number<std::size_t>(c, "low_rank_blocks");
  data.compressed.dense_blocks = r.number<std::size_t>(c, "dense_blocks");
  data.compressed.assembly_seconds = r.number<double>(c, "assembly_seconds");
  data.compressed.solve_seconds = r.number<double>(c, "solve_seconds");
  data.compressed.estimated_bytes = r.number<double>(c, "estimated_bytes");
  return data;
}

}  // namespace adit::bem
