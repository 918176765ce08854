#include "arguments.h"

namespace adit::cli {

Arguments::Arguments(const std::vector<std::string>& args, std::set<std::string> flags,
                     std::set<std::string> options, std::set<std::string> repeated) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i];
    if (arg.size() < 2 || arg[0] != '-') {
      positional_.push_back(arg);
      continue;
    }
    std::optional<std::string> inline_value;
    if (auto eq = arg.find('='); eq != std::string::npos && arg.rfind("--", 0) == 0) {
      inline_value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
    }
    if (flags.count(arg)) {
      if (inline_value) throw UsageError("option " + arg + " takes no value");
      flags_.insert(arg);
    } else if (options.count(arg) || repeated.count(arg)) {
      std::string value;
      if (inline_value) {
        value = *inline_value;
      } else if (i + 1 < args.size()) {
        value = args[++i];
      } else {
        throw UsageError("option " + arg + " needs a value");
      }
      auto& slot = values_[arg];
      if (options.count(arg) && !slot.empty()) throw UsageError("option " + arg + " given twice");
      slot.push_back(value);
    } else {
      throw UsageError("unknown option " + arg);
    }
  }
}

std::optional<std::string> Arguments::option(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end() || it->second.empty()) return std::nullopt;
  return it->second.front();
}

std::vector<std::string> Arguments::repeated(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

const std::string& Arguments::required_positional(std::size_t index,
                                                  const std::string& what) const {
  if (index >= positional_.size()) throw UsageError("missing " + what);
  return positional_[index];
}

}  // namespace adit::cli
