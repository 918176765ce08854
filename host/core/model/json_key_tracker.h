// The key path ("field_stress.sxx", "excavations[2].points[5]") at which
// nlohmann's parser is, followed through its parse callback, so an error the
// parser reports without a position (a number overflowing a double) can
// still name where it is in the file.
#pragma once

#include "core/model/model_file.h"

#include <string>
#include <vector>

namespace adit::core {

class JsonKeyTracker {
 public:
  // Pass to ModelJson::parse; keeps every value (it never filters).
  ModelJson::parser_callback_t callback();
  // The path of the value the parser is reading (the one it failed on, when
  // it throws), "(top level)" before any key.
  std::string path() const;

 private:
  struct Level {
    bool array = false;
    std::string key;  // objects: the last key read
    long index = -1;  // arrays: the element being read
  };
  void element_starts();
  std::vector<Level> levels_;
};

}  // namespace adit::core
