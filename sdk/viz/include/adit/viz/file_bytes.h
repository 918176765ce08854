// A whole input file in memory, for importers: binary-safe, and a folder,
// device or FIFO refused before opening (it would be read forever).
#pragma once

#include <string>

namespace adit::viz {

// Throws adit::Error naming the path when it is not a regular file or
// cannot be read.
std::string read_file_bytes(const std::string& path);

}  // namespace adit::viz
