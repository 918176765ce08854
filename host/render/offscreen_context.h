// An OpenGL 3.3 core context without a visible window, current on the
// calling thread while the object lives. Two ways to get one:
//   EGL surfaceless (Mesa): needs no X display at all, for servers and CI;
//   a hidden GLFW window: where a DISPLAY exists.
// GlEngine draws into its own framebuffer, so either works the same.
#pragma once

#include <memory>
#include <string>

namespace adit::render {

class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;
  virtual std::string kind() const = 0;  // "egl-surfaceless" or "glfw-hidden"
};

// Throw adit::Error saying what failed (no EGL device, no DISPLAY, ...).
std::unique_ptr<OffscreenContext> create_egl_surfaceless_context();
std::unique_ptr<OffscreenContext> create_glfw_hidden_context();
// A hidden GLFW window when DISPLAY is set, EGL surfaceless otherwise (and
// EGL when the window cannot be made).
std::unique_ptr<OffscreenContext> create_offscreen_context();

}  // namespace adit::render
