// The DXF importer plugin (dxflib): polylines by layer and face surfaces.
#include "dxf_reader.h"

#include <adit/parameter_reading.h>
#include <adit/plugin.h>
#include <adit/viz/file_bytes.h>

namespace adit::dxf {
namespace {

class DxfImporter final : public Importer {
 public:
  std::string id() const override { return "adit.importer.dxf"; }
  std::string name() const override { return "DXF drawings"; }
  std::string description() const override {
    return "Reads ASCII and binary DXF with dxflib: LWPOLYLINE and 2-D / 3-D POLYLINE (bulges sampled at the "
           "chord tolerance), LINE and ARC chains joined into polylines, CIRCLE, ELLIPSE, SPLINE "
           "(B-spline / NURBS from control points and knots), block INSERTs "
           "(nested, scaled, rotated, arrays), entity coordinate systems; 3DFACE, polyface and "
           "polygon meshes become one surface per layer. Layers are kept; $INSUNITS converts to metres.";
  }
  std::vector<ParamDesc> parameters() const override {
    return {real_param("chord_tolerance", 0.01, "m",
                       "Largest distance between an arc, ellipse or spline and the chords that replace it.", 1e-9),
            choice_param("unit", "auto", {"auto", "m", "mm", "cm", "km", "in", "ft", "us-ft"},
                         "Drawing unit; auto reads $INSUNITS (metres when absent)."),
            text_param("axes", "x y z",
                       "File axis that becomes model east, north, up, e.g. 'y x -z'; or the world "
                       "direction of the file's x, y, z, e.g. 'north,east,down'.")};
  }
  std::vector<std::string> extensions() const override { return {".dxf"}; }
  ImportedData read(const std::string& path, const ParamValues& params, Progress& progress) const override {
    const ParameterReader param(*this, params);
    DxfReadOptions options;
    options.chord_tolerance_m = param.real("chord_tolerance");
    options.unit = param.choice("unit");
    options.axes = param.text("axes");
    const std::string bytes = viz::read_file_bytes(path);
    return read_dxf(path, bytes, options, progress);
  }
};

}  // namespace
}  // namespace adit::dxf

ADIT_PLUGIN("adit.dxf_import", "DXF drawings (dxflib)", "1.0.0", "importer") {
  registrar.add<adit::dxf::DxfImporter>();
}
