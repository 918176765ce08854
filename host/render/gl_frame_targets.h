// The OpenGL engine's render targets for one picture size:
//   picture      single-sample colour texture (what the GUI shows and
//                read_pixels reads) and depth;
//   multisampled colour and depth drawn into and resolved into the picture,
//                only when more than one sample per pixel is asked for;
//   transparent  accumulation (rgba16f) and weight (r16f) targets of the
//                weighted blended pass, sharing the picture's depth.
// At one sample the frame is drawn straight into the picture and the
// transparent pass tests against its depth with no copy: a software
// renderer gains most of a frame from skipping both copies.
// Needs a current GL context; every call must happen with it current.
#pragma once

#include <array>

namespace adit::render {

class GlFrameTargets {
 public:
  GlFrameTargets() = default;
  ~GlFrameTargets();
  GlFrameTargets(const GlFrameTargets&) = delete;
  GlFrameTargets& operator=(const GlFrameTargets&) = delete;

  // Makes (or keeps) the targets for this size and sample count (1: none
  // multisampled). Switching the sample count keeps the picture, so the
  // last frame stays shown. Throws adit::Error when the driver refuses.
  void prepare(int width, int height, int samples);
  void release();

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }
  // Where the opaque meshes, the background and the overlay go.
  unsigned int draw_framebuffer() const;
  unsigned int picture_framebuffer() const { return picture_fbo_; }
  unsigned int picture_texture() const { return picture_colour_; }
  unsigned int transparent_framebuffer() const { return oit_fbo_; }
  unsigned int accumulation_texture() const { return oit_accumulation_; }
  unsigned int weight_texture() const { return oit_weight_; }

  // Copies the multisampled depth inside `box` (x, y, width, height in GL
  // window coordinates) into the shared depth the transparent pass tests
  // against; nothing to do at one sample.
  void share_depth(const std::array<int, 4>& box);
  // Resolves the multisampled colour into the picture; nothing to do at
  // one sample.
  void resolve();

 private:
  void make_single_sample(int width, int height);
  void make_multisampled(int samples);
  void release_multisampled();

  int width_ = 0, height_ = 0, samples_ = 1;
  unsigned int picture_fbo_ = 0, picture_colour_ = 0, picture_depth_ = 0;
  unsigned int oit_fbo_ = 0, oit_accumulation_ = 0, oit_weight_ = 0;
  int ms_samples_ = 0;  // of the multisampled targets made (0: none)
  unsigned int ms_fbo_ = 0, ms_colour_ = 0, ms_depth_ = 0;
};

}  // namespace adit::render
