// Errors a model opened with (render::ModelErrors::List). An invalid value
// shows its default in the document, so the analysis is refused until each
// error is settled, by editing what it names or by accepting the value
// shown: a default the user never chose must not reach a solve unseen.
#pragma once

#include "core/document/document.h"

#include <map>
#include <string>
#include <vector>

namespace adit::gui {

class ModelErrorList {
 public:
  struct Entry {
    std::string text;     // as `adit validate` prints it, key path first
    std::string section;  // the key path's first name: "material", "excavations", ...
  };

  // Replaces the list; document is the one just filled from the model.
  void reset(std::vector<std::string> errors, const core::Document& document);
  void clear() {
    entries_.clear();
    parked_.clear();
  }

  // Settles the errors of what the change edits: a settings section while
  // it differs from the one opened, or for good any entity of the kind an
  // error's list holds (entities dropped for an error can only be accepted).
  void on_change(const core::DocumentChange& change, const core::Document& document);
  void accept(std::size_t index);

  const std::vector<Entry>& entries() const { return entries_; }
  bool empty() const { return entries_.empty(); }

 private:
  std::vector<Entry> entries_;  // not settled
  std::vector<Entry> parked_;   // settled by a settings edit, back if it is undone
  core::DocumentSettings opened_;
  std::map<core::EntityId, core::EntityKind> kinds_;  // kept, so a removal can be told apart
};

// "excavations[2].parts[0].plugin: ..." -> "excavations"; "material.E: ..."
// -> "material"; text with no key path -> "".
std::string error_section(const std::string& error);

}  // namespace adit::gui
