#include "core/io/result_metadata.h"

#include "core/io/vtk_data_arrays.h"

#include <adit/error.h>

#include <cmath>

namespace adit::core {
namespace {

// VTK stores a string array as the bytes of each string, each ended by 0.
void write_strings(std::ostream& xml, const std::string& name, const std::vector<std::string>& values) {
  xml << "<Array type=\"String\" Name=\"" << xml_escape(name) << "\" NumberOfTuples=\"" << values.size()
      << "\" format=\"ascii\">\n";
  for (const std::string& v : values) {
    for (char c : v) xml << static_cast<int>(static_cast<unsigned char>(c)) << ' ';
    xml << "0\n";
  }
  xml << "</Array>\n";
}

}  // namespace

void write_field_data(std::ostream& xml, const ResultMetadata& metadata, const std::vector<StringArray>& extra) {
  xml << "<FieldData>\n";
  write_strings(xml, "stress_unit", {"MPa"});
  write_strings(xml, "length_unit", {"m"});
  write_strings(xml, "sign_convention", {"compression positive"});
  write_strings(xml, "tensor_components", {"xx yy zz xy yz zx"});
  if (!metadata.model_name.empty()) write_strings(xml, "model_name", {metadata.model_name});
  if (metadata.far_field) {
    xml << "<DataArray type=\"Float64\" Name=\"far_field_stress\" NumberOfTuples=\"1\" NumberOfComponents=\"6\" "
           "format=\"ascii\">\n";
    for (double v : *metadata.far_field) {
      if (!std::isfinite(v)) throw Error("the far field has a component that is not a finite number");
      put_vtk_number(xml, v);
      xml << ' ';
    }
    xml << "\n</DataArray>\n";
  }
  if (!metadata.solver_id.empty()) write_strings(xml, "solver", {metadata.solver_id});
  if (!metadata.solver_settings.empty()) {
    std::vector<std::string> settings;
    for (const auto& [name, value] : metadata.solver_settings) settings.push_back(name + " = " + value);
    write_strings(xml, "solver_settings", settings);
  }
  for (const StringArray& a : extra) write_strings(xml, a.first, a.second);
  xml << "</FieldData>\n";
}

}  // namespace adit::core
