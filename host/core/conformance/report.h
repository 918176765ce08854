// The outcome of a conformance run: every check, passed or failed, with the
// component it concerns and, when it failed, what was wrong.
#pragma once

#include <string>
#include <vector>

namespace adit::core::conformance {

struct CheckResult {
  std::string component_id;  // empty for checks on the library as a whole
  std::string check;         // "importer: empty file gives adit::Error"
  bool passed = false;
  std::string detail;        // why it failed, or a note; may be empty
};

class Report {
 public:
  // Later checks are recorded against this component ("" for the library).
  void set_component(const std::string& component_id) { component_ = component_id; }

  void pass(const std::string& check, const std::string& detail = {});
  void fail(const std::string& check, const std::string& detail);
  // Records a pass when ok, otherwise a failure with the detail; returns ok.
  bool expect(bool ok, const std::string& check, const std::string& detail = {});
  // Something worth printing that is neither a pass nor a failure
  // ("no sample file for .xyz; pass --sample to test reading").
  void note(const std::string& text);

  const std::vector<CheckResult>& results() const { return results_; }
  const std::vector<std::string>& notes() const { return notes_; }
  int passed() const;
  int failed() const;

 private:
  std::string component_;
  std::vector<CheckResult> results_;
  std::vector<std::string> notes_;
};

}  // namespace adit::core::conformance
