// Symbol visibility for SDK types. Plugins and the host build with hidden
// visibility; SDK classes stay default-visible so their typeinfo (exceptions,
// dynamic_cast) is one and the same across the plugin boundary.
#pragma once

#define ADIT_SDK_API __attribute__((visibility("default")))
