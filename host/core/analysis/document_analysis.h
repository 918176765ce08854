// The analysis request of a document (what the desktop program and
// `adit render` run): its assembled excavation meshes, settings and grids;
// and where the results go back into the document.
#pragma once

#include "core/analysis/analysis_pipeline.h"
#include "core/document/document.h"

#include <adit/solver.h>

#include <memory>
#include <vector>

namespace adit::core {

// The name of the dataset an analysis writes into the document.
inline const char* const kResultsDatasetName = "results";

// The document's far-field stress in the SDK's form (throws adit::Error
// naming the field_stress key when it is inconsistent).
FieldStress document_field_stress(const DocumentSettings& settings);

// The document's grids (lattices without fields).
std::vector<Grid3D> document_grids(const Document& document);

// Throws adit::Error naming the excavation when one has no assembled mesh,
// or when there is none at all.
AnalysisRequest document_analysis_request(const Document& document);

// The material's failure criterion configured from the settings; nullptr
// without one. Throws adit::Error naming material.criterion.
std::unique_ptr<MaterialStrength> document_strength(const PluginRegistry& registry,
                                                    const DocumentSettings& settings);

// Puts the dataset into the document under kResultsDatasetName, replacing an
// earlier one (not an undo step: results are derived, never saved).
EntityId store_results(Document& document, DatasetData results);

}  // namespace adit::core
