// Reads a seismic event catalogue (delimited text, one event a row) into a
// PointSet: positions in double precision, attributes "time" (seconds since
// the epoch, see origin_time.h), "magnitude", "energy" (J) and every other
// numeric column under its header name.
#pragma once

#include "column_mapping.h"

#include <adit/importer.h>
#include <adit/viz/delimited_text.h>

#include <optional>
#include <string>

namespace adit::catalogue {

using viz::Delimiter;
using viz::delimiter_name;
using viz::detect_delimiter;
using viz::split_cells;

struct CatalogueOptions {
  std::optional<Delimiter> delimiter;  // empty: detected from the header line
  std::string preset = "auto";
  ColumnRequest columns;
  bool energy_from_magnitude = false;  // log10 E[J] = 1.5 M + 4.8 when no energy column
};

// Throws adit::Error naming the file (and the line) on a malformed row, a
// missing mapped column or a file with no usable rows. Rows whose
// coordinates or origin time are empty or NaN are skipped and counted in
// the warnings ("skipped rows: N ..."), as are NaN cells per column.
ImportedData read_catalogue(const std::string& path, const std::string& bytes,
                            const CatalogueOptions& options, Progress& progress);

}  // namespace adit::catalogue
