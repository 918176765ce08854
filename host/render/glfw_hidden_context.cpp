// A hidden 1x1 GLFW window whose context the engine renders with (into its
// own framebuffer). Needs an X display: Debian's GLFW 3.3 is X11-only.
#include "render/offscreen_context.h"

#include <adit/error.h>

#include <GLFW/glfw3.h>

#include <cstdlib>

namespace adit::render {
namespace {

class GlfwHiddenContext final : public OffscreenContext {
 public:
  GlfwHiddenContext() {
    if (!std::getenv("DISPLAY")) throw Error("GLFW: no DISPLAY, cannot open a hidden window");
    if (!glfwInit()) throw Error("GLFW: cannot initialise (is the X display reachable?)");
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    window_ = glfwCreateWindow(1, 1, "adit offscreen", nullptr, nullptr);
    if (!window_) {
      glfwTerminate();
      throw Error("GLFW: cannot create an OpenGL 3.3 core context");
    }
    glfwMakeContextCurrent(window_);
  }
  ~GlfwHiddenContext() override {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  std::string kind() const override { return "glfw-hidden"; }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<OffscreenContext> create_glfw_hidden_context() {
  return std::make_unique<GlfwHiddenContext>();
}

std::unique_ptr<OffscreenContext> create_offscreen_context() {
  if (std::getenv("DISPLAY")) {
    try {
      return create_glfw_hidden_context();
    } catch (const Error&) {
      // A DISPLAY that does not answer: fall through to EGL.
    }
  }
  return create_egl_surfaceless_context();
}

}  // namespace adit::render
