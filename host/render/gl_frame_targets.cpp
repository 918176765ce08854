#include "render/gl_frame_targets.h"

#include <adit/error.h>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include "render/gl_texture.h"

#include <string>

namespace adit::render {

namespace {

using gl::make_texture;

// samples 0: an ordinary single-sample renderbuffer. (Mesa rounds a
// multisample request for 1 sample up to the smallest real MSAA count, so
// "1" must not go through the multisample call.)
GLuint make_renderbuffer(GLenum internal_format, int samples, int width, int height) {
  GLuint buffer = 0;
  glGenRenderbuffers(1, &buffer);
  glBindRenderbuffer(GL_RENDERBUFFER, buffer);
  if (samples > 1)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, internal_format, width, height);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, internal_format, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  return buffer;
}

void require_complete(const char* what, int width, int height) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw Error(std::string("render engine: cannot create a ") + std::to_string(width) + "x" +
                std::to_string(height) + " " + what + " framebuffer");
}

}  // namespace

GlFrameTargets::~GlFrameTargets() {
  release();
}

void GlFrameTargets::prepare(int width, int height, int samples) {
  samples_ = samples > 1 ? samples : 1;
  if (width != width_ || height != height_) {
    release();
    make_single_sample(width, height);
  }
  if (samples_ > 1 && ms_samples_ != samples_) make_multisampled(samples_);
}

void GlFrameTargets::make_single_sample(int width, int height) {
  width_ = width;
  height_ = height;
  picture_colour_ = make_texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, width, height, GL_NEAREST);
  picture_depth_ = make_renderbuffer(GL_DEPTH_COMPONENT24, 0, width, height);
  glGenFramebuffers(1, &picture_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, picture_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, picture_colour_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, picture_depth_);
  require_complete("picture", width, height);

  oit_accumulation_ = make_texture(GL_RGBA16F, GL_RGBA, GL_FLOAT, width, height, GL_NEAREST);
  oit_weight_ = make_texture(GL_R16F, GL_RED, GL_FLOAT, width, height, GL_NEAREST);
  glGenFramebuffers(1, &oit_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, oit_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, oit_accumulation_, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, oit_weight_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, picture_depth_);
  const GLenum both[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, both);
  require_complete("transparency", width, height);
}

void GlFrameTargets::make_multisampled(int samples) {
  release_multisampled();
  ms_colour_ = make_renderbuffer(GL_RGBA8, samples, width_, height_);
  ms_depth_ = make_renderbuffer(GL_DEPTH_COMPONENT24, samples, width_, height_);
  glGenFramebuffers(1, &ms_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms_colour_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, ms_depth_);
  ms_samples_ = samples;
  require_complete("multisampled", width_, height_);
}

void GlFrameTargets::release_multisampled() {
  glDeleteFramebuffers(1, &ms_fbo_);
  const GLuint buffers[] = {ms_colour_, ms_depth_};
  glDeleteRenderbuffers(2, buffers);
  ms_fbo_ = ms_colour_ = ms_depth_ = 0;
  ms_samples_ = 0;
}

void GlFrameTargets::release() {
  release_multisampled();
  const GLuint framebuffers[] = {picture_fbo_, oit_fbo_};
  glDeleteFramebuffers(2, framebuffers);
  const GLuint textures[] = {picture_colour_, oit_accumulation_, oit_weight_};
  glDeleteTextures(3, textures);
  glDeleteRenderbuffers(1, &picture_depth_);
  picture_fbo_ = oit_fbo_ = picture_colour_ = oit_accumulation_ = oit_weight_ = picture_depth_ = 0;
  width_ = height_ = 0;
}

unsigned int GlFrameTargets::draw_framebuffer() const {
  return samples_ > 1 ? ms_fbo_ : picture_fbo_;
}

void GlFrameTargets::share_depth(const std::array<int, 4>& box) {
  if (samples_ <= 1) return;
  const GLint x0 = box[0], y0 = box[1], x1 = box[0] + box[2], y1 = box[1] + box[3];
  glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, oit_fbo_);
  glBlitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
}

void GlFrameTargets::resolve() {
  if (samples_ <= 1) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, picture_fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

}  // namespace adit::render
