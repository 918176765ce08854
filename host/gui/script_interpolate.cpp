#include "gui/script_interpolate.h"

#include "core/model/grid_text.h"
#include "core/plugins/parameter_parsing.h"
#include "gui/app.h"
#include "gui/interpolate_form.h"

#include <adit/error.h>

#include <filesystem>

namespace adit::gui {
namespace {

const char* const kUsage =
    "interpolate DATASET|FILE.csv --field NAME [--plugin ID] [--param name=value]... "
    "[--grid ox,oy,oz,sx,sy,sz,nx,ny,nz] [--as NAME]";

}  // namespace

void run_interpolate_line(App& app, const std::vector<std::string>& t) {
  if (t.size() < 2 || t[1].rfind("--", 0) == 0) throw Error(std::string("usage: ") + kUsage);
  InterpolateForm form;
  form.open = app.interpolate.open;
  const std::string& source = t[1];
  form.from_csv = app.document.find_by_name(core::EntityKind::Dataset, source) == core::kNoEntity;
  (form.from_csv ? form.csv_path : form.dataset) = source;
  std::vector<std::string> assignments;
  for (std::size_t i = 2; i < t.size(); ++i) {
    if (i + 1 >= t.size()) throw Error(std::string("usage: ") + kUsage);
    const std::string& option = t[i];
    const std::string& value = t[++i];
    if (option == "--field")
      form.field = value;
    else if (option == "--plugin")
      form.plugin = value;
    else if (option == "--param")
      assignments.push_back(value);
    else if (option == "--grid") {
      form.grid = core::parse_grid_box(value, "", true, "interpolate --grid");
      form.grid_set = true;
    } else if (option == "--as")
      form.result_name = value;
    else
      throw Error("interpolate: unknown option '" + option + "' (usage: " + kUsage + ")");
  }
  if (form.field.empty()) throw Error("interpolate: --field NAME is required");
  if (form.from_csv && !std::filesystem::is_regular_file(source))
    throw Error("interpolate: the document has no dataset '" + source +
                "' and there is no file of that name");
  if (!assignments.empty()) {
    const core::ComponentEntry* entry = app.registry.find(form.plugin);
    if (!entry || entry->kind != Kind::Interpolator)
      throw Error("interpolate: --param needs --plugin naming a loaded interpolator, not '" +
                  form.plugin + "'");
    for (const std::string& a : assignments)
      core::apply_assignment(entry->parameters, form.parameters, a);
  }
  app.interpolate = form;
  if (!start_interpolation(app)) throw Error("interpolate: " + app.interpolate.error);
}

}  // namespace adit::gui
