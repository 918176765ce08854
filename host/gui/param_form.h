// A form drawn from a component's parameter descriptions: Real -> drag
// field with min / max and unit, Integer -> integer drag field, Boolean ->
// checkbox, Choice -> combo box, Text and Path -> text fields. The host
// needs to know nothing of the plugin to edit its parameters.
#pragma once

#include <adit/parameters.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace adit::gui {

struct ParamEdit {
  std::string name;
  ParamValue value;
  bool finished = false;  // the drag or text edit ended (break the undo merge)
};

// Draws one row per parameter; current values come from `values`, falling
// back to each default. Returns the edit made this frame, if any.
std::optional<ParamEdit> param_form(const std::vector<ParamDesc>& descs, const ParamValues& values);

}  // namespace adit::gui
