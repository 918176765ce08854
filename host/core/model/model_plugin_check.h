// Every plugin a model file names, checked against the plugins found before
// anything runs: the id names a component of the right kind, and each
// parameter value fits its description (a known name, its type, its range,
// one of its choices). Each problem is one error with its key path:
//   material.criterion.plugin: no failure criterion 'mohr-colomb'; available: ...
//   material.criterion.parameters.friction_angle: adit.failure_criterion.mohr_coulomb: parameter
//     'friction_angle' = 95 deg is outside its range [0, 89] deg
//   excavations[0].recipe[1].parameters.lenght: adit.extrude: unknown parameter ...
// Covered: material(s) criteria, analysis solver, recipe meshers, excavation
// and dataset importers, visuals. It reads the (migrated, overridden) JSON,
// so each path is the file's own; shapes the model reader refuses (a plugin
// that is not a string, say) are left to its errors. Only descriptions are
// read; no plugin code runs, so cross-parameter rules a plugin enforces in
// configure() are left to it.
#pragma once

#include "core/model/model_file.h"
#include "core/plugins/plugin_entries.h"

#include <vector>

namespace adit::core {

// components: what the registry loaded (PluginRegistry::components()).
// An empty solver id is the only solver loaded; with several, the solver's
// parameters are left to the run that picks one.
void check_model_plugins(const ModelJson& document, const std::vector<ComponentEntry>& components,
                         ModelDiagnostics& diagnostics);

}  // namespace adit::core
