// Analysis > Interpolate (issue 13, section 6): scattered samples, from a
// dataset in the document or a CSV of points with a field column (as
// `adit interpolate` reads), fitted by an interpolator plugin chosen from
// the loaded ones, evaluated on a grid off the GUI thread (progress and
// Cancel in the log panel), the result added to the document as a grid
// dataset shown on a cutting plane. No ImGui here: interpolate_window.cpp
// draws the form, the script's `interpolate` line and the tests fill it.
//
// The result dataset is named "SOURCE FIELD (PLUGIN)" unless a name is
// given: another plugin adds a dataset beside the first (to compare them),
// the same plugin again replaces its own. Either is one undo step.
#pragma once

#include "core/interpolation/scattered_samples.h"
#include "core/model/model.h"

#include <adit/parameters.h>

#include <functional>
#include <string>
#include <vector>

namespace adit::core {
class Document;
}

namespace adit::gui {

class App;

struct InterpolateForm {
  bool open = false;
  bool from_csv = false;  // the samples: a CSV file, or a dataset
  std::string dataset;    // a dataset with point sets or grids
  std::string csv_path;
  std::string field;        // the scalar to interpolate
  std::string plugin;       // interpolator id ("" = the first loaded)
  ParamValues parameters;   // its values, over the plugin's defaults
  core::GridSpec grid;      // origin, size, cells
  bool grid_set = false;    // false: the samples' box (grid_around, 32 cells)
  std::string result_name;  // "" = "SOURCE FIELD (PLUGIN)"
  std::string error;        // why the last run did not start or failed
  std::string last_result;  // the dataset the last run wrote
};

// A dataset's scalars that can be interpolated: its point sets'
// attributes and its grids' fields (nodes inside an opening left out).
std::vector<std::string> interpolable_fields(const core::Document& document,
                                             const std::string& dataset);
// Datasets with at least one such scalar, in document order.
std::vector<std::string> interpolable_datasets(const core::Document& document);

// Opens the form on `dataset` (the document tree's Interpolate... item):
// its first interpolable scalar unless the form's field is one of its, and
// the grid back to the samples' box.
void open_interpolate_form(InterpolateForm& form, const core::Document& document,
                           const std::string& dataset);

// The form's samples. Throws adit::Error naming the file, line or dataset.
core::ScatteredSamples form_samples(const core::Document& document, const InterpolateForm& form);

// The dataset name a run writes.
std::string interpolation_result_name(const InterpolateForm& form);

// Starts the run on the worker; `done` runs on the GUI thread once the
// result is in the document. False, with the reason in form.error and the
// log, when it cannot start (bad samples, no such plugin, a bad grid, the
// worker busy).
bool start_interpolation(App& app, std::function<void()> done = {});

}  // namespace adit::gui
