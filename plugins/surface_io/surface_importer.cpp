// The surface-file importer plugin: OBJ, STL (ASCII and binary) and OFF.
#include "surface_reader.h"

#include <adit/parameter_reading.h>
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
    return {text_param("axes", "x y z",
                       "File axis that becomes model east, north, up; e.g. 'y x -z' for a file with "
                       "x = north, y = east, z = down, which may also be written 'north,east,down' "
                       "(as `adit mesh --file-axes` takes it)."),
            choice_param("unit", "m", {"m", "mm", "cm", "km", "in", "ft", "us-ft"},
                         "Length unit of the file's coordinates; converted to metres.")};
  }
  std::vector<std::string> extensions() const override { return surface_extensions(); }
  ImportedData read(const std::string& path, const ParamValues& params,
                    Progress& progress) const override {
    const ParameterReader param(*this, params);
    const viz::AxisMapping mapping = viz::AxisMapping::parse(param.text("axes"), viz::metres_per_unit(param.choice("unit")));
    return read_surface_file(path, mapping, progress);
  }
};

}  // namespace
}  // namespace adit::surface_io

ADIT_PLUGIN("adit.surface_io", "Surface files (OBJ, STL, OFF)", "1.0.0", "importer") {
  registrar.add<adit::surface_io::SurfaceImporter>();
}
