// One 2D texture, clamped at its edges, for the OpenGL engine's targets and
// look-up tables. Needs a current GL context and GL_GLEXT_PROTOTYPES with
// <GL/glcorearb.h> included before this header.
#pragma once

namespace adit::render::gl {

// pixels: nullptr for a render target, else rows packed without padding.
inline GLuint make_texture(GLenum internal_format, GLenum format, GLenum type, int width, int height,
                           GLenum filter, const void* pixels = nullptr) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, internal_format, width, height, 0, format, type, pixels);
  glBindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

}  // namespace adit::render::gl
