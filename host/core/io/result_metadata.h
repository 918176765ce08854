// What a result file says about itself, written as VTK field data so a
// ParaView user sees it in the Information panel: always the units, the
// sign convention and the tensor component order; the model, far field and
// solver when the caller knows them.
#pragma once

#include <array>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace adit::core {

struct ResultMetadata {
  std::string model_name;                           // e.g. the model file's name
  std::optional<std::array<double, 6>> far_field;  // MPa, compression positive, xx yy zz xy yz zx
  std::string solver_id;                            // the solver component's id
  std::vector<std::pair<std::string, std::string>> solver_settings;  // name, value as text
};

// A named list of strings for the field data (e.g. surface_names).
using StringArray = std::pair<std::string, std::vector<std::string>>;

// The <FieldData> element, always ASCII (a few values). String arrays:
// stress_unit ("MPa"), length_unit ("m"), sign_convention ("compression
// positive"), tensor_components ("xx yy zz xy yz zx"), model_name, solver,
// solver_settings ("name = value" each), then `extra`; far_field_stress is
// a Float64 array of one 6-component tuple. Unknown items are left out.
void write_field_data(std::ostream& xml, const ResultMetadata& metadata, const std::vector<StringArray>& extra = {});

}  // namespace adit::core
