// Turns a collected drawing into SDK data in drawing units (WCS): block
// inserts expanded (nested, scaled, rotated, arrays), entity coordinate
// systems applied, bulges, arcs, ellipses and splines sampled (open ones
// join LINE/ARC chains like arcs), LINE/ARC chains joined, and
// 3DFACEs and polyface / polygon meshes gathered into one surface per layer.
#pragma once

#include "arcs.h"
#include "dxf_drawing.h"

#include <adit/importer.h>
#include <adit/progress.h>

#include <string>

namespace adit::dxf {

struct FlattenOptions {
  ArcSampling sampling;               // tolerance in drawing units
  std::size_t max_points = 20000000;  // output budget: refuse drawings that expand beyond it
  std::size_t max_instances = 1000000;  // block instances (arrays multiply)
  int max_depth = 32;                 // nesting of inserts
};

ImportedData flatten(const std::string& label, const DxfDrawing& drawing,
                     const FlattenOptions& options, Progress& progress);

}  // namespace adit::dxf
