// What a Document holds: entities with stable ids (never reused) and names.
// Entity data are plain host-side values, so undo commands can copy them.
#pragma once

#include "core/model/model.h"

#include <adit/dataset_importer.h>
#include <adit/geometry.h>
#include <adit/grid.h>
#include <adit/parameters.h>

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace adit::core {

using EntityId = std::uint64_t;
constexpr EntityId kNoEntity = 0;

// Polylines drawn, typed or imported (contours, paths, sections).
struct PolylineSetData {
  std::vector<Polyline> polylines;
};

// One input of a surface part: a polyline set entity, one inline polyline,
// or the open boundary of an earlier part of the same excavation (the
// model's {"boundary_of", "end"}). The part is held by entity id: ids are
// stable and never reused, so the reference survives renames and undo.
struct PartInputRef {
  EntityId polyline_set = kNoEntity;  // when not kNoEntity
  std::optional<Polyline> polyline;    // or this
  EntityId boundary_of = kNoEntity;    // or this SurfacePartData entity
  BoundaryEnd end = BoundaryEnd::All;  // with boundary_of
};

// A part of an opening made by a mesher; keeps its recipe so it can be
// rebuilt when its inputs change. surface is the last result (may be empty).
struct SurfacePartData {
  EntityId excavation = kNoEntity;  // the ExcavationData entity it belongs to
  std::string plugin;               // mesher id
  ParamValues parameters;
  std::vector<PartInputRef> inputs;
  TriangleSurface surface;
};

// An opening: an assembled closed mesh, from a surface file or from parts.
struct ExcavationData {
  std::string surface_file;  // absolute path, or "" when built from parts
  std::string importer;      // importer id for surface_file ("" = by extension)
  std::vector<EntityId> parts;  // SurfacePartData entities, in recipe order
  TriangleSurface mesh;         // assembled mesh, with result fields
};

// A 3D grid of sample points; grid holds the lattice and result fields.
struct GridData {
  GridSpec spec;  // origin, size, cells as in the model file (spec.name unused)
  Grid3D grid;
};

// Data with fields: imported from a file (source_file set; saved in the
// model) or produced by an analysis (source_file empty; not saved).
struct DatasetData {
  std::string source_file;
  std::string importer;
  ParamValues parameters;
  std::vector<TriangleSurface> surfaces;
  std::vector<Grid3D> grids;
  std::vector<PointSet> point_sets;
  std::vector<LabelledPoints> labelled_points;  // sensors
  std::vector<SegmentSet> segment_sets;         // ray paths
};

// A visualizer and its parameters, drawn when visible.
struct VisualLayerData {
  std::string plugin;
  ParamValues parameters;
  bool visible = true;
};

using EntityData = std::variant<PolylineSetData, SurfacePartData, ExcavationData, GridData,
                                DatasetData, VisualLayerData>;

enum class EntityKind { PolylineSet, SurfacePart, Excavation, Grid, Dataset, VisualLayer };
const char* entity_kind_name(EntityKind kind);  // "polyline set", ...
EntityKind kind_of(const EntityData& data);

struct Entity {
  EntityId id = kNoEntity;
  std::string name;
  EntityData data;

  EntityKind kind() const { return kind_of(data); }
};

// Approximate heap bytes of an entity (for the undo stack's memory limit).
std::size_t approximate_bytes(const Entity& entity);
std::size_t approximate_bytes(const EntityData& data);

}  // namespace adit::core
