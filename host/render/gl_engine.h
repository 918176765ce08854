// The OpenGL 3.3 core backend. Needs a current context (a GLFW window, a
// hidden GLFW window or an EGL surfaceless context, see offscreen_context.h)
// and draws into its own multisampled framebuffer; the resolved picture is
// a texture the GUI shows and read_pixels() returns.
#pragma once

#include "render/render_engine.h"

#include <cstddef>
#include <map>
#include <memory>

namespace adit::render {

class GlEngine final : public RenderEngine {
 public:
  // Compiles the shaders; throws adit::Error with the driver's log on failure.
  GlEngine();
  ~GlEngine() override;
  GlEngine(const GlEngine&) = delete;
  GlEngine& operator=(const GlEngine&) = delete;

  std::string backend_name() const override { return "opengl"; }
  MeshId upload_triangles(const RenderMesh& mesh) override;
  MeshId upload_lines(const RenderMesh& mesh) override;
  MeshId upload_glyphs(const GlyphSet& glyphs) override;
  MeshId upload_spheres(const SphereSet& spheres) override;
  void release(MeshId mesh) override;
  Bounds bounds(MeshId mesh) const override;
  void begin_frame(const FrameSettings& frame) override;
  void draw(MeshId mesh, const DrawStyle& style) override;
  void draw_colour_bar(const ColourBar& bar) override;
  void draw_axis_triad(const TriadLabels& labels) override;
  void end_frame() override;
  Image read_pixels() override;

  // The finished frame as a GL texture name (for ImGui::Image); flipped:
  // row 0 is the bottom.
  unsigned int colour_texture() const;
  // Multisampling: 1 turns it off (cheaper on software renderers), at most
  // what the driver offers; takes effect at the next frame, and the last
  // frame's picture stays readable meanwhile.
  void set_samples(int samples);
  int samples() const;
  // Spheres drawn as plain points that nearer ones hide are left out
  // (render/sphere_occlusion.h): on by default on a software renderer,
  // whose cost is per point; the picture is the same either way.
  void set_sphere_occlusion(bool on);
  bool sphere_occlusion() const;
  // How many spheres the last frame left out.
  std::size_t hidden_spheres() const;
  // Waits until every queued command has run (for timing frames).
  void finish();
  // Problems met since the last call (bad meshes, GL errors), for the log.
  std::vector<std::string> take_errors();
  // "llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Core Profile) Mesa 22.3.6"
  static std::string driver_description();
  // The current context draws on the CPU (Mesa llvmpipe, softpipe, swrast).
  static bool software_renderer();

 protected:
  void fail(const std::string& message) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace adit::render
