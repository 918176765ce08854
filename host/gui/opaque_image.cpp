#include "gui/opaque_image.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <cstdint>

namespace adit::gui {

void add_opaque_image(ImDrawList* list, unsigned int texture, ImVec2 a, ImVec2 b, ImVec2 uv_a, ImVec2 uv_b) {
  // The callbacks run inside the OpenGL3 backend's draw loop, which resets
  // its own state (blending back on) at ImDrawCallback_ResetRenderState.
  list->AddCallback([](const ImDrawList*, const ImDrawCmd*) { glDisable(GL_BLEND); }, nullptr);
  list->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture)), a, b, uv_a, uv_b);
  list->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
}

}  // namespace adit::gui
