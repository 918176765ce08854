#include "core/document/entity.h"

namespace adit::core {
namespace {

std::size_t bytes(const std::string& s) { return s.capacity(); }

std::size_t bytes(const FieldSet& set) {
  std::size_t n = 0;
  for (const Field& f : set.fields) n += sizeof(Field) + bytes(f.name) + f.values.size() * sizeof(double);
  return n;
}

std::size_t bytes(const Polyline& line) {
  return sizeof(Polyline) + bytes(line.name) + bytes(line.layer) + line.points.size() * sizeof(Vec3);
}

std::size_t bytes(const TriangleSurface& s) {
  return sizeof(TriangleSurface) + s.vertices.size() * sizeof(Vec3) +
         s.triangles.size() * sizeof(Triangle) + bytes(s.point_fields) + bytes(s.cell_fields);
}

std::size_t bytes(const Grid3D& g) { return sizeof(Grid3D) + bytes(g.fields) + g.mask.size(); }

std::size_t bytes(const PointSet& p) {
  return sizeof(PointSet) + p.positions.size() * sizeof(Vec3) + bytes(p.attributes);
}

std::size_t bytes(const LabelledPoints& p) {
  std::size_t n = sizeof(LabelledPoints) + p.positions.size() * sizeof(Vec3) + bytes(p.attributes);
  for (const std::string& label : p.labels) n += sizeof(std::string) + bytes(label);
  return n;
}

std::size_t bytes(const SegmentSet& s) {
  return sizeof(SegmentSet) + (s.starts.size() + s.ends.size()) * sizeof(Vec3) + bytes(s.attributes);
}

std::size_t bytes(const ParamValues& values) {
  std::size_t n = 0;
  for (const auto& [name, value] : values.all()) {
    n += 64 + name.size();  // map node overhead, roughly
    if (auto s = std::get_if<std::string>(&value)) n += s->size();
  }
  return n;
}

template <class T>
std::size_t sum(const std::vector<T>& items) {
  std::size_t n = 0;
  for (const T& item : items) n += bytes(item);
  return n;
}

struct DataBytes {
  std::size_t operator()(const PolylineSetData& d) const { return sum(d.polylines); }
  std::size_t operator()(const SurfacePartData& d) const {
    std::size_t n = bytes(d.parameters) + bytes(d.surface);
    for (const PartInputRef& in : d.inputs) n += sizeof(in) + (in.polyline ? bytes(*in.polyline) : 0);
    return n;
  }
  std::size_t operator()(const ExcavationData& d) const {
    return bytes(d.surface_file) + d.parts.size() * sizeof(EntityId) + bytes(d.mesh);
  }
  std::size_t operator()(const GridData& d) const { return bytes(d.grid); }
  std::size_t operator()(const DatasetData& d) const {
    return bytes(d.parameters) + sum(d.surfaces) + sum(d.grids) + sum(d.point_sets) +
           sum(d.labelled_points) + sum(d.segment_sets);
  }
  std::size_t operator()(const VisualLayerData& d) const { return bytes(d.parameters); }
};

}  // namespace

const char* entity_kind_name(EntityKind kind) {
  switch (kind) {
    case EntityKind::PolylineSet: return "polyline set";
    case EntityKind::SurfacePart: return "surface part";
    case EntityKind::Excavation: return "excavation";
    case EntityKind::Grid: return "grid";
    case EntityKind::Dataset: return "dataset";
    case EntityKind::VisualLayer: return "visual layer";
  }
  return "entity";
}

EntityKind kind_of(const EntityData& data) {
  // The variant's alternatives are in EntityKind order.
  return static_cast<EntityKind>(data.index());
}

std::size_t approximate_bytes(const EntityData& data) {
  return sizeof(EntityData) + std::visit(DataBytes{}, data);
}

std::size_t approximate_bytes(const Entity& entity) {
  return sizeof(Entity) + entity.name.size() + std::visit(DataBytes{}, entity.data);
}

}  // namespace adit::core
