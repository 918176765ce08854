// $INSUNITS codes of the DXF header to metres.
#pragma once

#include <optional>

namespace adit::dxf {

// Metres per drawing unit for an $INSUNITS code; nullopt for 0 (unitless)
// and codes without a length (unknown).
std::optional<double> metres_per_insunit(int code);
const char* insunit_name(int code);

}  // namespace adit::dxf
