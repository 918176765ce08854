// Conversions between the model file's Model and an editable Document.
#pragma once

#include "core/document/document.h"
#include "core/model/model.h"

#include <functional>
#include <string>
#include <vector>

namespace adit::core {

// Reading the external files a model names is the caller's business (it
// needs importer plugins); these callbacks do it. Either may be empty: the
// data then stay empty until loaded.
struct ModelFileLoaders {
  std::function<TriangleSurface(const ExcavationSpec& excavation)> surface;
  std::function<DatasetData(const DatasetSpec& dataset)> dataset;  // fills content
};

// Replaces the document's content by the model: settings, polyline sets, then
// for each excavation its entity followed by its recipe parts, grids,
// datasets, visual layers (ids in that order). Throws adit::Error naming the
// key when a recipe names an unknown polyline set.
void load_into_document(const Model& model, Document& document,
                        const ModelFileLoaders& loaders = {});

// The model to save. Datasets without a source file (analysis results),
// meshes and result fields are not part of the model file. Level plans are
// saved as their entries (level_plan_entries.h), their drawings and layers
// not as polyline sets and visuals. Throws
// adit::Error when a part input refers to a removed polyline set, or two
// polyline sets that recipes refer to share a name.
Model model_from_document(const Document& document);

// The visual layers model_from_document lists as "visuals", in that order.
std::vector<EntityId> saved_visual_layers(const Document& document);

}  // namespace adit::core
