// A script's `set KEY=VALUE`: the `--set` syntax of the command line applied
// to the open document's material, far field, solver parameters, grids and
// visual layers, as one undo step each, so a parameter study can run from one
// script (a far-field change updates the results by superposition, without a
// new solve).
#pragma once

#include <string>

namespace adit::gui {

class App;

// Throws adit::Error naming the key, before any edit, when it is not a
// material.*, field_stress.*, analysis.parameters.*, grids[i].* or
// visuals[i].* value (or would add or remove a grid or layer), or when the
// new value is invalid (the message the
// model file's reader gives, e.g. "material.nu must be below 0.5").
void set_model_value(App& app, const std::string& assignment);

}  // namespace adit::gui
