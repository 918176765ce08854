// A derived scalar (sigma1, max_shear, ux, ...) computed once for a whole
// field set and kept as a plain scalar field of the same name, for callers
// that sample it many times: a cutting plane swept by a slider otherwise
// solves the principal-stress cubic eight times per plane vertex on every
// refresh. ScalarSource::resolve finds the stored field before deriving, and
// it holds exactly the values and unit the derivation gives.
#pragma once

#include <adit/fields.h>

#include <cstddef>
#include <string>

namespace adit::viz {

// Adds the field and returns true; returns false and changes nothing when
// `name` is already a field of the set or is no derived scalar of it (the
// display then reports the name itself).
bool store_derived_scalar(FieldSet& fields, const std::string& name, std::size_t item_count);

}  // namespace adit::viz
