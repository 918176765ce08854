// The surface-file importer plugin: OBJ, STL (ASCII and binary) and OFF.
#include "surface_reader.h"

#include <adit/plugin.h>

namespace adit::surface_io {
namespace {

class SurfaceImporter final : public Importer {
 public:
  std::string id() const override { return "adit.importer.surface"; }
  std::string name() const override { return "Surface meshes (OBJ, STL, OFF)"; }
  std::string description() const override {
    return "Reads triangulated surfaces: Wavefront OBJ (each group or object a surface), STL "
           "ASCII and binary (corners welded into shared nodes where they coincide exactly) "
           "and OFF. Polygons are fanned into triangles.";
  }
  std::vector<ParamDesc> parameters() const override {
    ParamDesc axes;
    axes.name = "axes";
    axes.type = ParamType::Text;
    axes.default_value = std::string("x y z");
    axes.help = "File axis that becomes model east, north, up; e.g. 'y x -z' for a file with "
                "x = north, y = east, z = down, which may also be written 'north,east,down' "
                "(as `adit mesh --file-axes` takes it).";
    ParamDesc unit;
    unit.name = "unit";
    unit.type = ParamType::Choice;
    unit.default_value = std::string("m");
    unit.choices = {"m", "mm", "cm", "km", "in", "ft", "us-ft"};
    unit.help = "Length unit of the file's coordinates; converted to metres.";
    return {axes, unit};
  }
  std::vector<std::string> extensions() const override { return surface_extensions(); }
  ImportedData read(const std::string& path, const ParamValues& params,
                    Progress& progress) const override {
    std::string axes = params.has("axes") ? params.text("axes") : "x y z";
    std::string unit = params.has("unit") ? params.text("unit") : "m";
    return read_surface_file(path, AxisMapping::parse(axes, metres_per_unit(unit)), progress);
  }
};

}  // namespace
}  // namespace adit::surface_io

ADIT_PLUGIN("adit.surface_io", "Surface files (OBJ, STL, OFF)", "1.0.0", "importer") {
  registrar.add<adit::surface_io::SurfaceImporter>();
}
