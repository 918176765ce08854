// Filling a Document from files with importer plugins, shared by
// `adit render` and the desktop program: a model file (its excavation
// surfaces read by the importer for each file's extension) or a bare data
// file (OBJ, STL, OFF, DXF, ...: what the importer reads becomes entities).
#pragma once

#include "core/document/document.h"
#include "core/plugins/plugin_registry.h"

#include <adit/importer.h>
#include <adit/progress.h>

#include <string>
#include <vector>

namespace adit::render {

// Reads `path` with importer `importer_id` ("" = by extension) and its
// default parameters, or `params` (a model's datasets entry) over them.
// Plugin exceptions come back as adit::Error.
ImportedData import_file(const core::PluginRegistry& registry, const std::string& path,
                         const std::string& importer_id, Progress& progress, const ParamValues* params = nullptr);

// All surfaces of an import as one (vertices renumbered), named `name`.
TriangleSurface merge_surfaces(const std::vector<TriangleSurface>& surfaces, const std::string& name);

// True for ".adit" files.
bool is_model_file(const std::string& path);

// Everything read for a model file: the model, each excavation's surface
// (from its file, or built from its recipe by the mesher plugins), in model
// order; an empty surface when it could not be built (see warnings).
struct ModelContents {
  core::Model model;
  std::vector<TriangleSurface> excavation_surfaces;  // parallel to model.excavations
  std::vector<core::DatasetData> dataset_contents;   // parallel to model.datasets; empty if unreadable
  // Parallel to model.level_plans: each plan's drawing (empty if unreadable)
  // and its cutting plane layer (render/level_plans.h).
  std::vector<std::vector<Polyline>> level_plan_drawings;
  std::vector<core::VisualLayerData> level_plan_layers;
  std::vector<std::string> warnings;
  // With ModelErrors::List: the model's errors (key path first) and surface
  // files that could not be read; the model holds defaults in their place.
  std::vector<std::string> errors;
};

// Refuse: a model with errors throws core::InvalidModel (the command line).
// List: it opens, its errors listed in ModelContents::errors (the desktop
// program, so they can be fixed there).
enum class ModelErrors { Refuse, List };

// Touches no document, so it may run on a worker thread. Throws
// core::UnreadableModel / core::InvalidModel, or adit::Error when a surface
// file cannot be read (with ModelErrors::List, only UnreadableModel); a
// recipe that fails to build and a dataset file that cannot be read are only
// warnings.
ModelContents read_model(const std::string& path, const core::PluginRegistry& registry, Progress& progress,
                         ModelErrors errors = ModelErrors::Refuse);
// Replaces the document's content by the model's.
void fill_document(const ModelContents& contents, core::Document& document);

// read_model then fill_document.
void open_model(const std::string& path, const core::PluginRegistry& registry,
                core::Document& document, Progress& progress,
                std::vector<std::string>* warnings = nullptr);

// What an import adds: surfaces become one excavation named after the file
// (surface_file = path), polylines a polyline set, point sets a dataset.
// Returns the new entities' (name, data), for the caller to add directly or
// through undoable commands.
std::vector<std::pair<std::string, core::EntityData>> entities_from_import(
    const std::string& path, const std::string& importer_id, const ImportedData& data);

}  // namespace adit::render
