// The DXF importer plugin (dxflib): polylines by layer and face surfaces.
#include "dxf_reader.h"
#include "text_source.h"

#include <adit/plugin.h>

namespace adit::dxf {
namespace {

ParamDesc param(std::string name, ParamType type, ParamValue value, std::string unit, std::string help) {
  ParamDesc d;
  d.name = std::move(name);
  d.type = type;
  d.default_value = std::move(value);
  d.unit = std::move(unit);
  d.help = std::move(help);
  return d;
}

class DxfImporter final : public Importer {
 public:
  std::string id() const override { return "adit.importer.dxf"; }
  std::string name() const override { return "DXF drawings"; }
  std::string description() const override {
    return "Reads ASCII DXF with dxflib: LWPOLYLINE and 2-D / 3-D POLYLINE (bulges sampled at the "
           "chord tolerance), LINE and ARC chains joined into polylines, CIRCLE, ELLIPSE, SPLINE "
           "(B-spline / NURBS from control points and knots), block INSERTs "
           "(nested, scaled, rotated, arrays), entity coordinate systems; 3DFACE, polyface and "
           "polygon meshes become one surface per layer. Layers are kept; $INSUNITS converts to metres.";
  }
  std::vector<ParamDesc> parameters() const override {
    ParamDesc tolerance = param("chord_tolerance", ParamType::Real, 0.01, "m",
                                "Largest distance between an arc, ellipse or spline and the chords that replace it.");
    tolerance.min = 1e-9;
    ParamDesc unit = param("unit", ParamType::Choice, std::string("auto"), "",
                           "Drawing unit; auto reads $INSUNITS (metres when absent).");
    unit.choices = {"auto", "m", "mm", "cm", "km", "in", "ft", "us-ft"};
    ParamDesc axes = param("axes", ParamType::Text, std::string("x y z"), "",
                           "File axis that becomes model east, north, up, e.g. 'y x -z'; or the world "
                           "direction of the file's x, y, z, e.g. 'north,east,down'.");
    return {tolerance, unit, axes};
  }
  std::vector<std::string> extensions() const override { return {".dxf"}; }
  ImportedData read(const std::string& path, const ParamValues& params, Progress& progress) const override {
    DxfReadOptions options;
    if (params.has("chord_tolerance")) options.chord_tolerance_m = params.real("chord_tolerance");
    if (params.has("unit")) options.unit = params.text("unit");
    if (params.has("axes")) options.axes = params.text("axes");
    const std::string bytes = surface_io::read_file_bytes(path);
    return read_dxf(path, bytes, options, progress);
  }
};

}  // namespace
}  // namespace adit::dxf

ADIT_PLUGIN("adit.dxf_import", "DXF drawings (dxflib)", "1.0.0", "importer") {
  registrar.add<adit::dxf::DxfImporter>();
}
