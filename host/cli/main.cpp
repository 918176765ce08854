// `adit COMMAND [ARGS...]`: dispatches to the registered subcommands.
#include "arguments.h"
#include "command.h"

#include "core/plugins/crash_report.h"

#include <adit/error.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>

namespace adit::cli {

std::vector<Command>& command_table() {
  static std::vector<Command> table;
  return table;
}

namespace {

void print_overview(std::ostream& out) {
  auto commands = command_table();
  std::sort(commands.begin(), commands.end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
  out << "usage: adit COMMAND [ARGS...]\n\n"
         "Three-dimensional stress analysis of underground excavations.\n\ncommands:\n";
  for (const Command& c : commands) {
    out << "  " << c.name << std::string(c.name.size() < 14 ? 14 - c.name.size() : 1, ' ')
        << c.summary << "\n";
  }
  out << "\n'adit COMMAND --help' describes one command.\n";
}

}  // namespace
}  // namespace adit::cli

int main(int argc, char** argv) {
  using namespace adit::cli;
  // A plugin that crashes is named, with exit code 70 (crash_report.h).
  adit::core::install_plugin_crash_handler("adit");
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    print_overview(std::cerr);
    return kExitUsage;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_overview(std::cout);
    return kExitOk;
  }
  const auto& table = command_table();
  auto it = std::find_if(table.begin(), table.end(),
                         [&](const Command& c) { return c.name == args[0]; });
  if (it == table.end()) {
    std::cerr << "adit: unknown command '" << args[0] << "'\n";
    print_overview(std::cerr);
    return kExitUsage;
  }
  std::vector<std::string> rest(args.begin() + 1, args.end());
  if (std::find(rest.begin(), rest.end(), "--help") != rest.end()) {
    std::cout << it->usage;
    return kExitOk;
  }
  try {
    return it->run(rest);
  } catch (const UsageError& e) {
    std::cerr << "adit " << it->name << ": " << e.what() << "\n\n" << it->usage;
    return kExitUsage;
  } catch (const adit::Cancelled&) {
    std::cerr << "adit " << it->name << ": cancelled\n";
    return 130;
  } catch (const adit::NotEnoughMemory& e) {
    std::cerr << "adit " << it->name << ": not enough memory: " << e.what() << "\n";
    return kExitNotEnoughMemory;
  } catch (const std::exception& e) {
    std::cerr << "adit " << it->name << ": " << e.what() << "\n";
    return kExitUsage;
  }
}
