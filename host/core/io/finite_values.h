// Result files never hold inf, and NaN only where a file format documents it
// (grid points inside an opening): writers check every value before writing.
#pragma once

#include <adit/fields.h>

#include <cstdint>
#include <string>
#include <vector>

namespace adit::core {

// Throws adit::Error naming the field, the `item` ("point", "cell") and its
// index at the first value that is NaN or infinite.
void require_finite(const Field& field, const std::string& item);

// The same for raw values of `components` per item (e.g. coordinates).
void require_finite(const std::vector<double>& values, std::size_t components, const std::string& what,
                    const std::string& item);

}  // namespace adit::core
