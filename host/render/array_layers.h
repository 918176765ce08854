// A microseismic array in the scene: sensors as octahedral markers (picked
// by name, see picking.h) and ray paths as line segments from source to
// receiver, so the array's coverage reads beside the events and stresses.
#pragma once

#include "core/document/document.h"
#include "render/picking.h"
#include "render/scene.h"

#include <adit/dataset_importer.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace adit::render {

// Markers about 1/40 of the sensors' extent across (at least 1 m), green.
SceneLayer sensor_markers(const LabelledPoints& sensors, const std::string& name);

// One segment a ray, pale cyan, drawn thin.
SceneLayer ray_lines(const SegmentSet& rays, const std::string& name);

// The marker's size for a sensor set: what the markers and picking share.
double sensor_marker_size(const LabelledPoints& sensors);

// A sensor under a ray: the nearest marker it passes through (a sphere of
// the marker's half size), with its name and attributes, for picking.
struct SensorPick {
  std::string dataset;
  std::string name;
  std::size_t sensor = 0;
  Vec3 position;
  double distance = 0.0;  // along the ray to the marker
  std::vector<std::pair<std::string, double>> attributes;
};
std::optional<SensorPick> pick_sensor(const core::Document& document, const Ray& ray);

}  // namespace adit::render
