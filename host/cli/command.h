// A subcommand of `adit`. Each command lives in its own file and registers
// itself with a static CommandRegistration, so adding one touches no table.
#pragma once

#include <string>
#include <vector>

namespace adit::cli {

// Exit codes shared by every command.
constexpr int kExitOk = 0;
constexpr int kExitInvalidInput = 1;  // the input was read but is invalid
constexpr int kExitUsage = 2;         // bad usage or unreadable input
constexpr int kExitNotEnoughMemory = 3;  // valid input, but the work would not fit in memory

struct Command {
  std::string name;
  std::string summary;  // one line for `adit --help`
  std::string usage;    // full text for `adit NAME --help`
  int (*run)(const std::vector<std::string>& args) = nullptr;
};

std::vector<Command>& command_table();

struct CommandRegistration {
  explicit CommandRegistration(Command command) { command_table().push_back(std::move(command)); }
};

}  // namespace adit::cli
