// Checks on what a DatasetImporter (SDK 2.2) returned, as
// imported_data_checks.h does for ImportedData: labels and ends matching
// their points, attribute and grid field sizes matching their items, finite
// coordinates, a positive spacing along every axis with more than one node,
// and exact equality of two reads.
#pragma once

#include <adit/dataset_importer.h>

#include <string>

namespace adit::core::conformance {

// Empty when valid, otherwise the first problem, naming the entity.
std::string find_problem(const ImportedDataset& data);

// Grids + labelled point sets + segment sets.
std::size_t entity_count(const ImportedDataset& data);

// Empty when the two are identical bit for bit, otherwise the first difference.
std::string find_difference(const ImportedDataset& a, const ImportedDataset& b);

}  // namespace adit::core::conformance
