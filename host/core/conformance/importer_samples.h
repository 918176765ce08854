// Small valid files in common formats, so the importer battery can check
// reading (and truncation of a valid file) without a sample from the user.
// Each is a unit tetrahedron (surfaces), a closed square (drawings) or
// three seismic events (catalogues, ".csv" and ".tsv").
#pragma once

#include <string>
#include <vector>

namespace adit::core::conformance {

struct SampleFile {
  std::string label;     // "ASCII STL tetrahedron"
  std::string contents;  // the file's bytes
};

// The built-in samples for a lower-case extension with the dot (".obj",
// ".stl", ".off", ".dxf", ".csv", ".tsv"); none for other extensions.
std::vector<SampleFile> builtin_samples(const std::string& extension);

// The samples for a DatasetImporter (SDK 2.2) of ".csv" or ".tsv": a
// microseismic array's sensors, ray paths and grid points of velocity and
// confidence, as adit.importer.array_csv reads them; none for others.
std::vector<SampleFile> builtin_dataset_samples(const std::string& extension);

}  // namespace adit::core::conformance
