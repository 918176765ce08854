// How every picture shows a strength factor (walls, cutting planes,
// isosurfaces; adit render and the desktop program alike), as rock-mechanics
// users read it: the "strength" colour map over 0 to 2, so SF = 1 is the
// band edge in the middle of the bar, everything below it (overstressed)
// warm, red to pale orange, and everything above it cool, pale to deep
// blue; SF above 2 takes the top colour. Labels fall at round numbers
// (steps of 0.5, 0.25 or 0.2).
#pragma once

#include "render/render_engine.h"

#include <glm/vec3.hpp>

#include <string>

namespace adit::render {

// "strength_factor", also as a field of a named set ("walls.strength_factor").
bool is_strength_factor(const std::string& field);

// The bar's intervals for a layer that asked for `requested` (0: smooth):
// 10 from 10 up, 8 from 5, else 4, so 1 is an edge and labels are round.
int strength_factor_intervals(int requested);

// The mapping of every strength-factor layer: strength map, 0 to 2.
ScalarMapping strength_factor_mapping(int intervals);

// The colour a mapping gives a value, as the mesh shader computes it (band
// centres for a banded mapping).
glm::vec3 mapped_colour(const ScalarMapping& mapping, float value);

}  // namespace adit::render
