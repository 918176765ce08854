#include "run_adit.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace adit::test {

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

std::string Run::last_line() const {
  std::string text = out;
  while (!text.empty() && text.back() == '\n') text.pop_back();
  const std::size_t newline = text.rfind('\n');
  return newline == std::string::npos ? text : text.substr(newline + 1);
}

Run run_adit(const std::string& arguments, const std::string& plugin_path, const std::string& environment) {
  char out_name[] = "/tmp/adit-cli-out-XXXXXX";
  char err_name[] = "/tmp/adit-cli-err-XXXXXX";
  const int out_fd = ::mkstemp(out_name);
  const int err_fd = ::mkstemp(err_name);
  if (out_fd < 0 || err_fd < 0) throw std::runtime_error("mkstemp failed");
  ::close(out_fd);
  ::close(err_fd);
  const std::string command = environment + " XDG_DATA_HOME=/nonexistent/adit-test ADIT_PLUGIN_PATH='" + plugin_path + "' '" +
                              std::string(ADIT_BINARY_DIR) + "/bin/adit' " + arguments + " >" + out_name +
                              " 2>" + err_name + " </dev/null";
  const int status = std::system(command.c_str());
  Run run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = slurp(out_name);
  run.err = slurp(err_name);
  std::remove(out_name);
  std::remove(err_name);
  return run;
}

}  // namespace adit::test
