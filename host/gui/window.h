// The GLFW window with its OpenGL 3.3 core context and Dear ImGui set up on
// it (the GLFW and OpenGL3 backends from Debian's libimgui-dev), plus the
// theme and font. Throws adit::Error when no window can be opened.
#pragma once

#include "render/image.h"

#include <string>

struct GLFWwindow;

namespace adit::gui {

class MainWindow {
 public:
  MainWindow(int width, int height, const std::string& title);
  ~MainWindow();
  MainWindow(const MainWindow&) = delete;
  MainWindow& operator=(const MainWindow&) = delete;

  bool close_requested() const;
  void cancel_close();
  void set_title(const std::string& title);
  // Polls events (waits a little when idle) and starts an ImGui frame.
  void begin_frame(bool idle);
  // Renders ImGui into the back buffer (not yet shown).
  void render();
  // The back buffer as drawn by render(), before swap().
  render::Image read_back_buffer() const;
  void swap();
  // Waits for the GPU (or software renderer) to finish (for timing frames).
  void finish();
  int width() const;  // the framebuffer's size in pixels
  int height() const;

 private:
  GLFWwindow* window_ = nullptr;
  std::string title_;
};

}  // namespace adit::gui
