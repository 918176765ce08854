// A path that is not a regular file is refused before it is opened, saying
// what it is: /dev/zero or a FIFO would otherwise be read forever, and a
// folder would be reported as a missing file.
#include "surface_reader.h"
#include "surface_test_util.h"

#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <cstdio>
#include <string>

using namespace adit;
using namespace adit::surface_io;
using namespace adit::viz;

namespace {

std::string refusal(const std::string& path) {
  SilentProgress progress;
  try {
    read_surface_file(path, AxisMapping(), progress);
  } catch (const Error& e) {
    return e.what();
  }
  return "read";
}

}  // namespace

TEST_CASE("a device, a folder, a FIFO and a missing file are each called what they are") {
  CHECK(refusal("/dev/zero") == "/dev/zero: is a device, not a file");
  const std::string folder = std::string(ADIT_BINARY_DIR) + "/tests";
  CHECK(refusal(folder) == folder + ": is a directory, not a file");
  const std::string missing = folder + "/surface_io_no_such_file.obj";
  CHECK(refusal(missing) == missing + ": file not found");
  const std::string fifo = folder + "/surface_io_tmp_pipe.obj";
  std::remove(fifo.c_str());
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  const std::string message = refusal(fifo);  // returns at once: nothing opens the pipe
  std::remove(fifo.c_str());
  CHECK(message == fifo + ": is a FIFO (named pipe), not a file");
}
