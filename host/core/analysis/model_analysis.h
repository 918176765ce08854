// The analysis request of a model file (what the command line runs): its
// excavation surfaces built or read by the plugins (model_excavations.h),
// material, far field, solver and criterion, and its grids.
#pragma once

#include "core/analysis/analysis_pipeline.h"
#include "core/model/model.h"
#include "core/plugins/plugin_registry.h"

#include <adit/progress.h>

namespace adit::core {

// Throws adit::Error naming the excavation, its file or its recipe part.
AnalysisRequest model_analysis_request(const Model& model, const PluginRegistry& registry, Progress& progress);

}  // namespace adit::core
