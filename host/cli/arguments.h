// A small argument reader for the subcommands: positional arguments, flags
// (--json), options with a value (--out DIR or --out=DIR) and repeatable
// options (--set k=v --set k2=v2). Unknown options are usage errors.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace adit::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Arguments {
 public:
  // flags: options without value; options: with one value; repeated: with a
  // value, may appear many times. Names include the dashes ("--out", "-o").
  Arguments(const std::vector<std::string>& args, std::set<std::string> flags,
            std::set<std::string> options, std::set<std::string> repeated = {});

  bool flag(const std::string& name) const { return flags_.count(name) != 0; }
  std::optional<std::string> option(const std::string& name) const;
  std::vector<std::string> repeated(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }
  // The single positional argument, or a UsageError naming what is missing.
  const std::string& required_positional(std::size_t index, const std::string& what) const;

 private:
  std::set<std::string> flags_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

}  // namespace adit::cli
