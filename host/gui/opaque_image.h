// An image in an ImGui draw list drawn without blending. The viewport's
// picture is opaque, and without blending a software renderer need not
// read back the window under its 600,000 pixels every frame.
#pragma once

#include <imgui.h>

namespace adit::gui {

// `texture` is a GL texture name; uv_a and uv_b as for ImDrawList::AddImage.
void add_opaque_image(ImDrawList* list, unsigned int texture, ImVec2 a, ImVec2 b, ImVec2 uv_a, ImVec2 uv_b);

}  // namespace adit::gui
