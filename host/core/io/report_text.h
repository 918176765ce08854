// JSON reports for people and scripts (`--json` of check, validate, import,
// plugins, conformance). They quote file names, which on Linux are bytes
// and need not be UTF-8: such bytes are shown as U+FFFD rather than failing
// the whole report (nlohmann's strict dump throws on them).
#pragma once

#include <string>

namespace adit::core {

template <class Json>
std::string report_text(const Json& report, int indent = 2) {
  return report.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace adit::core
