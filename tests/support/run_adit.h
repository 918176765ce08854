// Runs the built `adit` program with a clean plugin environment and
// captures what it printed and its exit code.
#pragma once

#include <string>

namespace adit::test {

struct Run {
  int exit_code = -1;
  std::string out;   // standard output
  std::string err;   // standard error
  std::string last_line() const;  // of standard output
};

// arguments is appended to the program path as is (shell syntax). The
// per-user folder points nowhere and ADIT_PLUGIN_PATH is plugin_path;
// environment ("NAME=value ...", shell syntax) is set too.
Run run_adit(const std::string& arguments, const std::string& plugin_path = "", const std::string& environment = "");

}  // namespace adit::test
