// Checks on what an importer returned, shared by the importer battery and
// any other battery that imports: indices in range, finite coordinates,
// field sizes that match their items, and exact equality of two reads.
#pragma once

#include <adit/importer.h>

#include <string>

namespace adit::core::conformance {

// Empty when valid, otherwise the first problem, naming the entity:
// "surface 'roof': triangle 7 uses vertex 120 of 100".
std::string find_problem(const ImportedData& data);

// Entities in the file: polylines + surfaces + point sets.
std::size_t entity_count(const ImportedData& data);

// Empty when the two are identical, bit for bit, otherwise the first
// difference.
std::string find_difference(const ImportedData& a, const ImportedData& b);

}  // namespace adit::core::conformance
