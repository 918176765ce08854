// Interface kinds by name, as plugins declare them ("importer,mesher") and as
// the command line and JSON output spell them.
#pragma once

#include <adit/component.h>

#include <string>
#include <vector>

namespace adit::core {

const std::vector<Kind>& all_kinds();

}  // namespace adit::core
