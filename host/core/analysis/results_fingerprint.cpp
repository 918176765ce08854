#include "core/analysis/results_fingerprint.h"

#include <adit/error.h>

#include <boost/uuid/detail/sha1.hpp>

#include <cstdio>
#include <cstring>
#include <type_traits>

namespace adit::core {
namespace {

std::string digest_hex(boost::uuids::detail::sha1& sha) {
  boost::uuids::detail::sha1::digest_type digest;
  sha.get_digest(digest);
  char text[41];
  for (int i = 0; i < 5; ++i) std::snprintf(text + 8 * i, 9, "%08x", digest[i]);
  return text;
}

// Feeds values into one SHA-1: numbers by their bytes (exact), text with its
// length, so "ab","c" and "a","bc" differ.
class Hasher {
 public:
  template <class T>
  Hasher& add(const T& value) {
    static_assert(std::is_arithmetic_v<T>);
    sha_.process_bytes(&value, sizeof value);
    return *this;
  }
  Hasher& add(const std::string& text) {
    add(std::uint64_t(text.size()));
    sha_.process_bytes(text.data(), text.size());
    return *this;
  }
  Hasher& add(const Vec3& p) { return add(p.x).add(p.y).add(p.z); }
  std::string hex() { return digest_hex(sha_); }

 private:
  boost::uuids::detail::sha1 sha_;
};

// Integers and reals alike by value, so 2 and 2.0 from two readers agree.
void add_value(Hasher& h, const ParamValue& value) {
  if (const auto* i = std::get_if<long long>(&value))
    h.add('n').add(double(*i));
  else if (const auto* d = std::get_if<double>(&value))
    h.add('n').add(*d);
  else if (const auto* b = std::get_if<bool>(&value))
    h.add('b').add(char(*b));
  else
    h.add('s').add(std::get<std::string>(value));
}

}  // namespace

std::string ResultsFingerprint::combined() const {
  return Hasher().add(meshes).add(material).add(solver).add(parameters).add(plugin).hex();
}

std::vector<std::string> ResultsFingerprint::changes_since(const ResultsFingerprint& kept) const {
  std::vector<std::string> changes;
  if (meshes != kept.meshes) changes.push_back("the meshes");
  if (material != kept.material) changes.push_back("the material");
  if (solver != kept.solver) changes.push_back("the solver");
  if (parameters != kept.parameters) changes.push_back("the solver's parameters");
  if (plugin != kept.plugin)
    changes.push_back("the solver plugin (" + kept.plugin + " -> " + plugin + ")");
  return changes;
}

ResultsFingerprint results_fingerprint(const AnalysisRequest& request,
                                       const PluginRegistry& registry) {
  const ComponentEntry* entry = registry.find(request.solver_id);
  if (!entry || entry->kind != Kind::Solver)
    registry.create<Solver>(request.solver_id);  // throws, listing solvers
  ResultsFingerprint f;
  Hasher meshes;
  meshes.add(std::uint64_t(request.problem.excavations.size()));
  for (const TriangleSurface& s : request.problem.excavations) {
    meshes.add(s.name).add(std::uint64_t(s.vertices.size())).add(std::uint64_t(s.triangles.size()));
    for (const Vec3& v : s.vertices) meshes.add(v);
    for (const Triangle& t : s.triangles) meshes.add(t[0]).add(t[1]).add(t[2]);
  }
  f.meshes = meshes.hex();
  f.material = Hasher().add(request.problem.material.E).add(request.problem.material.nu).hex();
  f.solver = request.solver_id;
  Hasher parameters;
  for (const ParamDesc& desc : entry->parameters) {
    if (desc.name == "threads") continue;
    parameters.add(desc.name);
    const auto& given = request.solver_parameters.all();
    const auto it = given.find(desc.name);
    add_value(parameters, it != given.end() ? it->second : desc.default_value);
  }
  f.parameters = parameters.hex();
  std::string version = "?";
  for (const LibraryEntry& library : registry.libraries())
    if (library.path == entry->plugin_path) version = library.version;
  f.plugin = entry->plugin_id + " " + version;
  return f;
}

std::string far_field_hash(const FieldStress& field) {
  Hasher h;
  for (double s : field.stress) h.add(s);
  h.add(char(field.gravitational)).add(field.reference_elevation);
  for (double g : field.gradient) h.add(g);
  return h.hex();
}

std::string lattice_hash(const Grid3D& grid) {
  return Hasher()
      .add(grid.name)
      .add(grid.origin)
      .add(grid.spacing)
      .add(grid.dims[0])
      .add(grid.dims[1])
      .add(grid.dims[2])
      .hex();
}

std::string sha1_hex(const void* data, std::size_t size) {
  boost::uuids::detail::sha1 sha;
  sha.process_bytes(data, size);
  return digest_hex(sha);
}

}  // namespace adit::core
