// Why a path cannot be read as a data file, in words a user understands:
// "is a directory", "is a FIFO (named pipe)", "is a device", "not found".
// Checked before opening, so /dev/zero or a pipe is refused at once instead
// of being read forever or reported as missing.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace adit {

// Nothing when path is a regular file (or a link to one); otherwise the
// reason it is not, without the path.
inline std::optional<std::string> not_a_data_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  switch (status.type()) {
    case fs::file_type::regular: return std::nullopt;
    case fs::file_type::not_found: return std::string("file not found");
    case fs::file_type::directory: return std::string("is a directory, not a file");
    case fs::file_type::fifo: return std::string("is a FIFO (named pipe), not a file");
    case fs::file_type::socket: return std::string("is a socket, not a file");
    case fs::file_type::character:
    case fs::file_type::block: return std::string("is a device, not a file");
    default:
      if (error) return "cannot be read: " + error.message();
      return std::string("is not a regular file");
  }
}

}  // namespace adit
