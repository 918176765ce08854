#include <adit/viz/file_bytes.h>

#include <adit/error.h>
#include <adit/file_checks.h>

#include <fstream>
#include <optional>
#include <sstream>

namespace adit::viz {

std::string read_file_bytes(const std::string& path) {
  // Before opening: /dev/zero or a FIFO would be read forever.
  if (const std::optional<std::string> problem = not_a_data_file(path)) throw Error(path + ": " + *problem);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw Error(path + ": read error");
  return std::move(buffer).str();
}

}  // namespace adit::viz
