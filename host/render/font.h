// The font for viewport labels (colour bar, axis triad): DejaVu Sans when
// the system has it, otherwise Dear ImGui's built-in font. Rasterised once
// into an atlas with ImGui's font atlas (stb_truetype); no ImGui context is
// needed, so the command line uses it too.
#pragma once

#include <glm/vec2.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

struct ImFontAtlas;
struct ImFont;

namespace adit::render {

struct GlyphQuad {
  glm::vec2 p0, p1;    // pixels, relative to the pen at the top of the line
  glm::vec2 uv0, uv1;  // atlas coordinates
  float advance = 0;
};

class Font {
 public:
  explicit Font(float pixel_size = 15.0f);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  float line_height() const;
  glm::vec2 text_size(const std::string& text) const;
  // false for characters the font lacks (they are skipped).
  bool glyph(unsigned int codepoint, GlyphQuad& quad) const;
  glm::vec2 white_uv() const;  // an opaque texel, for untextured shapes

  // RGBA8 atlas (white with coverage in alpha).
  int atlas_width() const { return width_; }
  int atlas_height() const { return height_; }
  const std::vector<std::uint8_t>& atlas_pixels() const { return pixels_; }
  const std::string& source() const { return source_; }  // file or "built-in"

 private:
  std::unique_ptr<ImFontAtlas> atlas_;
  ImFont* font_ = nullptr;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> pixels_;
  std::string source_;
};

}  // namespace adit::render
