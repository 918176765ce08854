// `--set key=value` for scripted parameter studies: "material.E=50000",
// "excavations[1].surface=b.obj", "analysis.parameters.tolerance=1e-8".
// The value is read as JSON when it parses (numbers, true, [1,2,3],
// "quoted"), else taken as a plain string. Missing object keys on the way are
// created; array indexes must exist.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace adit::core {

// Throws adit::Error naming the assignment and the failing path segment.
// For both plain and key-ordered JSON (model files use the ordered one).
void apply_override(nlohmann::json& document, const std::string& assignment);
void apply_override(nlohmann::ordered_json& document, const std::string& assignment);
void apply_overrides(nlohmann::json& document, const std::vector<std::string>& assignments);
void apply_overrides(nlohmann::ordered_json& document,
                     const std::vector<std::string>& assignments);

}  // namespace adit::core
