// The last mesh check of the desktop program (Geometry > Check meshes): the
// surfaces as they were checked, the report, its defect rows and the row
// selected in the Mesh check panel. Stale once an excavation changed since.
#pragma once

#include "core/document/entity.h"
#include "meshcheck/defect_list.h"
#include "meshcheck/mesh_check.h"

#include <adit/geometry.h>

#include <optional>
#include <string>
#include <vector>

namespace adit::gui {

// Where a checked surface came from.
struct CheckedSurface {
  core::EntityId excavation = core::kNoEntity;
  core::EntityId part = core::kNoEntity;  // set when an unassembled part was checked
  bool from_file = false;                 // the excavation reads a surface file
};

struct MeshCheckState {
  bool ran = false;
  bool stale = false;
  bool panel_open = false;
  std::vector<TriangleSurface> surfaces;  // as checked, named after their excavations
  std::vector<CheckedSurface> sources;    // parallel to surfaces
  core::MeshCheckReport report;
  core::DefectList defects;
  std::optional<std::size_t> selected;  // row of defects.rows
  bool scroll_to_selected = false;      // the panel brings the row into sight once
};

}  // namespace adit::gui
