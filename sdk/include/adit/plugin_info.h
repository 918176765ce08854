// The handshake record every plugin carries in its ELF section
// ".adit_plugin". The host reads it from the file before loading the
// library, so a plugin built for another SDK, or with another data layout of
// any type that crosses the boundary, is refused without any of its code
// running.
#pragma once

#include <adit/dataset_importer.h>
#include <adit/failure_criterion.h>
#include <adit/fields.h>
#include <adit/geometry.h>
#include <adit/grid.h>
#include <adit/importer.h>
#include <adit/parameters.h>
#include <adit/render_geometry.h>
#include <adit/solver.h>
#include <adit/version.h>
#include <adit/visualizer.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace adit {

constexpr char kPluginMagic[8] = {'A', 'D', 'I', 'T', 'P', 'L', 'G', '1'};

// The slots of the layout signature: sizeof of every type that crosses the
// plugin boundary, as this compiler and standard library lay it out (the
// spirit of IMGUI_CHECKVERSION). Within a major version slots are only ever
// appended, so a plugin of an older minor version fills a prefix of them and
// the host compares that prefix (docs/plugins.md, "Versioning").
constexpr int kLayoutCapacity = 48;
constexpr int kLayoutSlots = 28;  // 25 in SDK 2.0 and 2.1
constexpr const char* kLayoutSlotNames[kLayoutSlots] = {
    "std::string",      "std::vector<double>", "Vec3",          "Polyline",       "TriangleSurface",
    "Grid3D",           "ParamValue",          "ParamDesc",     "RenderGeometry", "SolveProblem",
    "ParamValues",      "Field",               "FieldSet",      "PointSet",       "ImportedData",
    "VisualInput",      "SolveStats",          "PointResult",   "Material",       "FieldStress",
    "RenderMesh",       "GlyphInstance",       "GlyphSet",      "std::optional<double>",
    "std::vector<std::string>",
    // SDK 2.2
    "LabelledPoints",   "SegmentSet",          "ImportedDataset"};

struct LayoutSignature {
  std::uint32_t count;  // slots filled, kLayoutSlots of the SDK that built it
  std::uint32_t slot[kLayoutCapacity];
};

template <class... Types>
constexpr LayoutSignature layout_of() {
  LayoutSignature layout{static_cast<std::uint32_t>(sizeof...(Types)), {static_cast<std::uint32_t>(sizeof(Types))...}};
  return layout;
}

constexpr LayoutSignature current_layout() {
  // In the order of kLayoutSlotNames.
  return layout_of<std::string, std::vector<double>, Vec3, Polyline, TriangleSurface,
                   Grid3D, ParamValue, ParamDesc, RenderGeometry, SolveProblem,
                   ParamValues, Field, FieldSet, PointSet, ImportedData,
                   VisualInput, SolveStats, PointResult, Material, FieldStress,
                   RenderMesh, GlyphInstance, GlyphSet, std::optional<double>,
                   std::vector<std::string>, LabelledPoints, SegmentSet, ImportedDataset>();
}
static_assert(current_layout().count == kLayoutSlots, "one name per layout slot");
static_assert(kLayoutSlots <= kLayoutCapacity, "the record has room for every slot");

// Fixed-size, constant-initialized: it is bytes in the file, not code. The
// first three fields keep their place in every SDK version, so any host can
// tell which version wrote a record before reading the rest.
struct PluginInfo {
  char magic[8];
  std::uint32_t sdk_major;
  std::uint32_t sdk_minor;
  LayoutSignature layout;
  char id[64];        // "adit.surface_io"
  char name[96];      // "Surface importer (OBJ, STL, OFF)"
  char version[32];   // the plugin's own version, "1.0.0"
  char kinds[96];     // comma-separated kind names, "importer,mesher"
};

}  // namespace adit
