#include "core/model/json_key_tracker.h"

namespace adit::core {

void JsonKeyTracker::element_starts() {
  if (!levels_.empty() && levels_.back().array) ++levels_.back().index;
}

ModelJson::parser_callback_t JsonKeyTracker::callback() {
  return [this](int, nlohmann::json::parse_event_t event, ModelJson& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
        element_starts();
        levels_.push_back({false, "", -1});
        break;
      case Event::array_start:
        element_starts();
        levels_.push_back({true, "", -1});
        break;
      case Event::object_end:
      case Event::array_end:
        if (!levels_.empty()) levels_.pop_back();
        break;
      case Event::key:
        if (!levels_.empty() && parsed.is_string()) levels_.back().key = parsed.get<std::string>();
        break;
      case Event::value:
        element_starts();
        break;
    }
    return true;
  };
}

std::string JsonKeyTracker::path() const {
  std::string out;
  for (std::size_t i = 0; i < levels_.size(); ++i) {
    const Level& level = levels_[i];
    if (level.array) {
      // An outer array's element is open; in the innermost one the parser
      // is reading the element after the last it finished.
      const long index = i + 1 == levels_.size() ? level.index + 1 : level.index;
      out += "[" + std::to_string(index) + "]";
    } else if (!level.key.empty()) {
      out += (out.empty() ? "" : ".") + level.key;
    }
  }
  return out.empty() ? "(top level)" : out;
}

}  // namespace adit::core
