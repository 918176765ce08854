// Interface kinds by name, as plugins declare them ("importer,mesher") and as
// the command line and JSON output spell them.
#pragma once

#include <adit/component.h>

#include <optional>
#include <string>
#include <vector>

namespace adit::core {

const std::vector<Kind>& all_kinds();
// The inverse of adit::kind_name: "failure-criterion" -> Kind::FailureCriterion.
std::optional<Kind> kind_from_name(const std::string& name);

}  // namespace adit::core
