#include "dxf_reader.h"

#include "dxf_collector.h"
#include "dxf_flatten.h"
#include "dxf_units.h"

#include <adit/error.h>
#include <adit/viz/axis_mapping.h>

#include <cmath>

namespace adit::dxf {

ImportedData read_dxf(const std::string& label, std::string_view bytes, const DxfReadOptions& options,
                      Progress& progress) {
  if (!(options.chord_tolerance_m > 0) || !std::isfinite(options.chord_tolerance_m))
    throw Error("chord_tolerance must be a positive length");
  progress.report(0, "reading " + label);
  const DxfDrawing drawing = collect_drawing(label, bytes);
  progress.check();

  std::vector<std::string> notes;
  double metres = 1.0;
  if (options.unit == "auto") {
    if (auto m = metres_per_insunit(drawing.insunits)) {
      metres = *m;
    } else {
      notes.push_back(label + ": " +
                      (drawing.insunits < 0 ? std::string("no $INSUNITS")
                                            : "$INSUNITS " + std::to_string(drawing.insunits) + " (" +
                                                  insunit_name(drawing.insunits) + ")") +
                      "; coordinates taken as metres");
    }
  } else {
    metres = viz::metres_per_unit(options.unit);
  }

  FlattenOptions flat;
  flat.sampling.tolerance = options.chord_tolerance_m / metres;
  flat.sampling.max_segments = options.max_arc_segments;
  flat.max_points = options.max_points;
  ImportedData data = flatten(label, drawing, flat, progress);

  const viz::AxisMapping mapping = viz::AxisMapping::parse(options.axes, metres);
  for (Polyline& p : data.polylines)
    for (Vec3& v : p.points) v = mapping.to_model(v);
  for (TriangleSurface& s : data.surfaces) viz::map_surface(s, mapping);
  data.length_unit = "m";
  data.warnings.insert(data.warnings.begin(), notes.begin(), notes.end());
  progress.report(1, "reading " + label);
  return data;
}

}  // namespace adit::dxf
