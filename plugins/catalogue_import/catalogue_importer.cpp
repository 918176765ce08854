// The seismic event catalogue importer plugin: delimited text with column
// mapping by parameters, presets or header names.
#include "catalogue_reader.h"

#include <adit/parameter_reading.h>
#include <adit/plugin.h>
#include <adit/viz/file_bytes.h>

namespace adit::catalogue {
namespace {

std::string column_help(Role role) {
  return std::string("Header of the ") + role_name(role) +
         " column; empty: from the preset or found by name.";
}

class CatalogueImporter final : public Importer {
 public:
  std::string id() const override { return "adit.importer.catalogue_csv"; }
  std::string name() const override { return "Seismic event catalogue (CSV)"; }
  std::string description() const override {
    return "Reads microseismic event catalogues from comma, semicolon, tab or whitespace delimited "
           "text with a "
           "header line: coordinates x/y/z, easting/northing/elevation or with depth positive down "
           "(z = -depth), "
           "origin time in one ISO-like column or split across year/month/day/hour/minute/second "
           "(the 'time' "
           "attribute, seconds since 1970-01-01T00:00:00Z), magnitude and energy (J); every other "
           "numeric column "
           "is kept as an attribute. Rows without usable coordinates or time are skipped and "
           "counted; NaN cells "
           "are counted per column.";
  }
  std::vector<ParamDesc> parameters() const override {
    std::vector<ParamDesc> params = {
        choice_param("delimiter", "auto", {"auto", "comma", "semicolon", "tab", "whitespace"},
                     "Cell delimiter; auto detects it from the header line."),
        choice_param("preset", "auto", preset_names(),
                     "A common layout: toc2me (Year..second, Easting, Northing, TVD depth, MW), "
                     "xyz (time, x, y, z, "
                     "magnitude, energy), en_depth (time, easting, northing, depth, magnitude, "
                     "energy); auto finds "
                     "columns by their header names."),
        choice_param("z_positive", "auto", {"auto", "up", "down"},
                     "Whether the z column is an elevation (up) or a depth (down, z = -depth); "
                     "auto: depth when "
                     "the header says depth or TVD."),
        boolean_param(
            "energy_from_magnitude", false,
            "Without an energy column, energy from magnitude: log10 E[J] = 1.5 M + 4.8.")};
    for (std::size_t r = 0; r < kRoleCount; ++r)
      params.push_back(text_param(std::string(role_name(static_cast<Role>(r))) + "_column", "",
                                  column_help(static_cast<Role>(r))));
    return params;
  }
  std::vector<std::string> extensions() const override { return {".csv", ".tsv"}; }
  ImportedData read(const std::string& path, const ParamValues& params,
                    Progress& progress) const override {
    const ParameterReader param(*this, params);
    CatalogueOptions options;
    const std::string delimiter = param.choice("delimiter");
    if (delimiter == "comma") options.delimiter = Delimiter::Comma;
    if (delimiter == "semicolon") options.delimiter = Delimiter::Semicolon;
    if (delimiter == "tab") options.delimiter = Delimiter::Tab;
    if (delimiter == "whitespace") options.delimiter = Delimiter::Whitespace;
    options.preset = param.choice("preset");
    const std::string z = param.choice("z_positive");
    options.columns.vertical = z == "up"     ? Vertical::Up
                               : z == "down" ? Vertical::Down
                                             : Vertical::Auto;
    for (std::size_t r = 0; r < kRoleCount; ++r)
      options.columns.names[r] =
          param.text(std::string(role_name(static_cast<Role>(r))) + "_column");
    options.energy_from_magnitude = param.boolean("energy_from_magnitude");
    const std::string bytes = viz::read_file_bytes(path);
    return read_catalogue(path, bytes, options, progress);
  }
};

}  // namespace
}  // namespace adit::catalogue

ADIT_PLUGIN("adit.catalogue_import", "Seismic event catalogues", "1.0.0", "importer") {
  registrar.add<adit::catalogue::CatalogueImporter>();
}
