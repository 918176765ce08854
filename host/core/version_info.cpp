// Placeholder-free anchor so adit_core always has a translation unit: the
// host's own SDK version, used in messages about refused plugins.
#include <adit/version.h>

namespace adit::core {

const char* host_sdk_version() { return ADIT_SDK_VERSION_STRING; }

}  // namespace adit::core
