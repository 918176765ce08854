// SDK version. A plugin built for another major version is refused; a plugin
// built for a newer minor version than the host is refused too (it may call
// what the host does not have).
#pragma once

#define ADIT_SDK_VERSION_MAJOR 1
#define ADIT_SDK_VERSION_MINOR 0

#define ADIT_STRINGIFY_IMPL(x) #x
#define ADIT_STRINGIFY(x) ADIT_STRINGIFY_IMPL(x)
#define ADIT_SDK_VERSION_STRING \
  ADIT_STRINGIFY(ADIT_SDK_VERSION_MAJOR) "." ADIT_STRINGIFY(ADIT_SDK_VERSION_MINOR)
