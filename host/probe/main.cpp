// `adit-plugin-probe FILE`: loads one plugin library in this throw-away
// process, lets it register and describe its components, and prints the
// verdict as JSON: {"accepted", "reason", "library", "components"}, the
// last two as in `adit plugins --json`. The registry of `adit` and
// `adit-gui` runs it before a library's code ever runs in their own process
// (core/plugins/library_probe.h): a library that crashes or hangs here
// takes only this process down.
//
// The verdict goes to descriptor 3 when the caller opened it (so whatever
// the library prints cannot spoil it), else to standard output.
#include "core/plugins/plugin_registry.h"
#include "core/plugins/registry_json.h"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <unistd.h>
#include <cstdio>
#include <string>

namespace {

bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: adit-plugin-probe PLUGIN_FILE\n");
    return 2;
  }
  const int verdict_fd = ::fcntl(3, F_GETFD) != -1 ? 3 : STDOUT_FILENO;
  using namespace adit::core;
  PluginRegistry registry({}, ProbeSettings::in_process());
  const LibraryEntry entry = registry.load_file(argv[1]);
  nlohmann::json components = nlohmann::json::array();
  for (const ComponentEntry& component : registry.components())
    components.push_back(component_to_json(component));
  const nlohmann::json verdict = {{"accepted", entry.loaded},
                                  {"reason", entry.reason},
                                  {"library", library_to_json(entry)},
                                  {"components", components}};
  return write_all(verdict_fd, verdict.dump() + "\n") ? 0 : 1;
}
