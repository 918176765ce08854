// The version of Adit: one number for the SDK, the CMake package
// (find_package(Adit 2.0)) and the programs. This file is its only
// definition; the top-level CMakeLists.txt reads it for project(VERSION).
//
// The handshake compares major and minor (docs/plugins.md, "Versioning"): a
// plugin built for another major version is refused; one built for a newer
// minor version than the host is refused too (it may use what the host does
// not have); an older minor is accepted, because a minor version only adds.
// The patch number changes nothing a plugin can see.
#pragma once

#define ADIT_SDK_VERSION_MAJOR 2
#define ADIT_SDK_VERSION_MINOR 2
#define ADIT_SDK_VERSION_PATCH 0

#define ADIT_STRINGIFY_IMPL(x) #x
#define ADIT_STRINGIFY(x) ADIT_STRINGIFY_IMPL(x)
#define ADIT_SDK_VERSION_STRING \
  ADIT_STRINGIFY(ADIT_SDK_VERSION_MAJOR) "." ADIT_STRINGIFY(ADIT_SDK_VERSION_MINOR)
