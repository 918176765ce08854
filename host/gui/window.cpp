#include "gui/window.h"


#include <adit/error.h>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdint>
#include <fstream>

namespace adit::gui {
namespace {

void apply_theme() {
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;
  style.FrameRounding = 3.0f;
  style.GrabRounding = 3.0f;
  style.PopupRounding = 4.0f;
  style.FramePadding = ImVec2(6, 4);
  style.ItemSpacing = ImVec2(8, 5);
  style.WindowBorderSize = 1.0f;
  ImVec4* c = style.Colors;
  c[ImGuiCol_WindowBg] = ImVec4(0.12f, 0.13f, 0.15f, 1.0f);
  c[ImGuiCol_ChildBg] = ImVec4(0.12f, 0.13f, 0.15f, 1.0f);
  c[ImGuiCol_PopupBg] = ImVec4(0.14f, 0.15f, 0.17f, 0.98f);
  c[ImGuiCol_MenuBarBg] = ImVec4(0.16f, 0.17f, 0.20f, 1.0f);
  c[ImGuiCol_TitleBg] = ImVec4(0.16f, 0.17f, 0.20f, 1.0f);
  c[ImGuiCol_TitleBgActive] = ImVec4(0.19f, 0.21f, 0.25f, 1.0f);
  c[ImGuiCol_FrameBg] = ImVec4(0.20f, 0.22f, 0.25f, 1.0f);
  c[ImGuiCol_Header] = ImVec4(0.24f, 0.36f, 0.52f, 0.75f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.28f, 0.42f, 0.60f, 0.85f);
  c[ImGuiCol_Button] = ImVec4(0.24f, 0.32f, 0.44f, 1.0f);
  c[ImGuiCol_ButtonHovered] = ImVec4(0.30f, 0.42f, 0.58f, 1.0f);
  c[ImGuiCol_PlotHistogram] = ImVec4(0.30f, 0.62f, 0.55f, 1.0f);
  c[ImGuiCol_Border] = ImVec4(0.24f, 0.26f, 0.30f, 1.0f);
}

void load_font() {
  // The same DejaVu Sans the viewport labels use, when present.
  ImGuiIO& io = ImGui::GetIO();
  const char* path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  if (std::ifstream(path).good() && io.Fonts->AddFontFromFileTTF(path, 15.0f)) return;
  io.Fonts->AddFontDefault();
}

}  // namespace

MainWindow::MainWindow(int width, int height, const std::string& title) : title_(title) {
  if (!glfwInit()) throw Error("cannot open a window: GLFW cannot initialise (no X display?)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw Error("cannot open a window with an OpenGL 3.3 core context");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; nothing to remember
  apply_theme();
  load_font();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

MainWindow::~MainWindow() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool MainWindow::close_requested() const { return glfwWindowShouldClose(window_); }
void MainWindow::cancel_close() { glfwSetWindowShouldClose(window_, GLFW_FALSE); }

void MainWindow::set_title(const std::string& title) {
  if (title == title_) return;
  title_ = title;
  glfwSetWindowTitle(window_, title.c_str());
}

void MainWindow::begin_frame(bool idle) {
  // Idle: wait for input (at most 0.25 s, so autosave and the worker are
  // still looked after); busy: keep drawing for the progress bar.
  if (idle)
    glfwWaitEventsTimeout(0.25);
  else
    glfwPollEvents();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void MainWindow::render() {
  ImGui::Render();
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

render::Image MainWindow::read_back_buffer() const {
  render::Image image;
  glfwGetFramebufferSize(window_, &image.width, &image.height);
  image.rgba.resize(std::size_t(image.width) * image.height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  render::flip_rows(image);
  return image;
}

void MainWindow::swap() { glfwSwapBuffers(window_); }

void MainWindow::finish() { glFinish(); }

int MainWindow::width() const {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  return width;
}

int MainWindow::height() const {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  return height;
}

}  // namespace adit::gui
