// Splitting delimited text (CSV, semicolon, tab, whitespace) into cells,
// and the header names of such tables compared without case and units:
// what the importers of seismic catalogues and array files share.
#pragma once

#include <string>
#include <vector>

namespace adit::viz {

enum class Delimiter { Comma, Semicolon, Tab, Whitespace };

// "comma", "semicolon", "tab", "whitespace".
const char* delimiter_name(Delimiter d);

// The delimiter of a header line: tab, semicolon or comma if present (in
// that order of preference, the most frequent wins), else whitespace.
Delimiter detect_delimiter(const std::string& header);

// Cells of one line, each trimmed of blanks; double quotes around a cell are
// removed ("" inside is one quote) and protect delimiters. Runs of blanks
// are one delimiter for Whitespace.
std::vector<std::string> split_cells(const std::string& line, Delimiter d);

// The header name compared: lower case, without "(...)" / "[...]" units,
// spaces, '_', '-' and '.'; "Easting (m)" -> "easting".
std::string normalised(const std::string& header_cell);
// The unit in parentheses or brackets, "Easting (m)" -> "m"; "" if none.
std::string unit_of(const std::string& header_cell);

}  // namespace adit::viz
