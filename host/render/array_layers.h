// A microseismic array in the scene: sensors as octahedral markers (picked
// by name, see picking.h) and ray paths as line segments from source to
// receiver, so the array's coverage reads beside the events and stresses.
#pragma once

#include "render/scene.h"

#include <adit/dataset_importer.h>

#include <string>

namespace adit::render {

// Markers about 1/40 of the sensors' extent across (at least 1 m), green.
SceneLayer sensor_markers(const LabelledPoints& sensors, const std::string& name);

// One segment a ray, pale cyan, drawn thin.
SceneLayer ray_lines(const SegmentSet& rays, const std::string& name);

// The marker's size for a sensor set: what the markers and picking share.
double sensor_marker_size(const LabelledPoints& sensors);

}  // namespace adit::render
