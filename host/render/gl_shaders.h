// GLSL 330 sources of the backend's programs and a compile helper.
#pragma once

#include <string>

namespace adit::render::gl {

extern const char* const kMeshVertex;
extern const char* const kShadingLibrary;  // libraries, see build_program
extern const char* const kOutputLibrary;
extern const char* const kMeshFragment;
extern const char* const kSphereVertex;
extern const char* const kSphereFragment;
extern const char* const kBackgroundVertex;
extern const char* const kBackgroundFragment;
extern const char* const kCompositeFragment;
extern const char* const kOverlayVertex;
extern const char* const kOverlayFragment;

// Links a program, `defines` ("#define LIT\n"...) inserted after each
// source's #version line and the libraries (functions) after them in the
// fragment and vertex shader; throws adit::Error with the compiler log
// naming `what`.
unsigned int build_program(const char* vertex, const char* fragment, const std::string& what,
                           const std::string& defines = "", const std::string& fragment_library = "",
                           const std::string& vertex_library = "");

}  // namespace adit::render::gl
