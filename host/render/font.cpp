#include "render/font.h"

#include <imgui.h>

#include <cstring>
#include <fstream>

namespace adit::render {
namespace {

// Where Debian (fonts-dejavu-core) and other distributions put DejaVu Sans.
const char* const kFontCandidates[] = {
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
};

bool readable(const char* path) { return std::ifstream(path).good(); }

}  // namespace

Font::Font(float pixel_size) : atlas_(std::make_unique<ImFontAtlas>()) {
  for (const char* path : kFontCandidates) {
    if (!readable(path)) continue;
    ImFontConfig config;
    config.OversampleH = 3;
    config.OversampleV = 2;
    font_ = atlas_->AddFontFromFileTTF(path, pixel_size, &config);
    if (font_) {
      source_ = path;
      break;
    }
  }
  if (!font_) {
    ImFontConfig config;
    config.SizePixels = pixel_size;
    font_ = atlas_->AddFontDefault(&config);
    source_ = "built-in";
  }
  unsigned char* data = nullptr;
  atlas_->GetTexDataAsRGBA32(&data, &width_, &height_);
  pixels_.assign(data, data + std::size_t(width_) * height_ * 4);
  atlas_->ClearTexData();
}

Font::~Font() = default;

float Font::line_height() const { return font_->FontSize; }

glm::vec2 Font::text_size(const std::string& text) const {
  const ImVec2 size =
      font_->CalcTextSizeA(font_->FontSize, 1e9f, 0.0f, text.c_str(), text.c_str() + text.size());
  return {size.x, size.y};
}

bool Font::glyph(unsigned int codepoint, GlyphQuad& quad) const {
  const ImFontGlyph* g = font_->FindGlyphNoFallback(static_cast<ImWchar>(codepoint));
  if (!g) return false;
  quad.p0 = {g->X0, g->Y0};
  quad.p1 = {g->X1, g->Y1};
  quad.uv0 = {g->U0, g->V0};
  quad.uv1 = {g->U1, g->V1};
  quad.advance = g->AdvanceX;
  return true;
}

glm::vec2 Font::white_uv() const { return {atlas_->TexUvWhitePixel.x, atlas_->TexUvWhitePixel.y}; }

}  // namespace adit::render
