// The surfaces of a model's excavations as the model defines them: read
// from the excavation's surface file by an importer plugin, or built from
// its recipe by the mesher plugins (excavation_builder.h). One place for
// this, so `adit mesh`, `adit check`, `adit solve` and the desktop program
// all analyse the same mesh.
#pragma once

#include "core/mesh/excavation_builder.h"
#include "core/model/model.h"
#include "core/plugins/plugin_registry.h"

#include <adit/progress.h>

#include <string>
#include <vector>

namespace adit::core {

struct ModelExcavation {
  std::string name;
  // A recipe gives one surface; a file gives the surfaces it holds (a file
  // with one surface has it named after the excavation).
  std::vector<TriangleSurface> surfaces;
  bool from_recipe = false;
  ExcavationMesh build;  // statistics and notes of a recipe build
};

// Throws adit::Error naming the excavation, its file or its recipe part.
ModelExcavation model_excavation(const Model& model, const ExcavationSpec& excavation,
                                 const PluginRegistry& registry, Progress& progress);

// Every excavation's surfaces, in model order; throws adit::Error when the
// model has none.
std::vector<TriangleSurface> model_excavation_surfaces(const Model& model,
                                                       const PluginRegistry& registry,
                                                       Progress& progress);

}  // namespace adit::core
