// View > Along cutting plane: an orthographic view straight at a cutting
// plane layer (the classic section view), whatever its orientation.
#pragma once

#include "core/document/entity.h"

#include <optional>
#include <string>

#include <glm/vec3.hpp>

namespace adit::gui {

class App;

// The plane's normal in model (= scene) directions, as the cutting plane
// visualizer reads its parameters; nullopt for another kind of layer or a
// zero normal.
std::optional<glm::vec3> cutting_plane_normal(const core::VisualLayerData& layer);

// Looks at the named (or, for "", the selected) cutting plane layer along
// its normal, orthographic, and fits. Throws adit::Error naming the layer
// when it is not a cutting plane.
void view_along_cutting_plane(App& app, const std::string& layer_name);

}  // namespace adit::gui
