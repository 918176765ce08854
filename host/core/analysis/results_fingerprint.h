// What a kept solution depends on (core/analysis/kept_results.h), hashed
// part by part so a stale one can say what changed: the meshes solved
// (names, vertices, triangles), the material, the solver, its parameters
// with defaults filled in (all but "threads", which changes how fast, not
// what), and the plugin library's id and version. The far field is not a
// part: every Solution follows a new one by superposition
// (Solution::set_field_stress), so it is applied again instead.
#pragma once

#include "core/analysis/analysis_pipeline.h"
#include "core/plugins/plugin_registry.h"

#include <adit/grid.h>
#include <adit/solver.h>

#include <string>
#include <vector>

namespace adit::core {

struct ResultsFingerprint {
  std::string meshes, material, solver, parameters, plugin;  // SHA-1 in hex; plugin: "id version"

  // One hash of all parts.
  std::string combined() const;
  // What differs from `kept`, in words ("the meshes", "the material", ...).
  std::vector<std::string> changes_since(const ResultsFingerprint& kept) const;
};

// Throws adit::Error listing the solvers when the request's solver is not loaded.
ResultsFingerprint results_fingerprint(const AnalysisRequest& request,
                                       const PluginRegistry& registry);

// A hash of a far field and of a grid's lattice (name, origin, spacing, dims).
std::string far_field_hash(const FieldStress& field);
std::string lattice_hash(const Grid3D& grid);

// SHA-1 of bytes in hex, for the files of a kept result.
std::string sha1_hex(const void* data, std::size_t size);

}  // namespace adit::core
