#include "gui/script.h"

#include "core/document/commands.h"
#include "core/mesh/excavation_builder.h"
#include "core/modelling/polyline_commands.h"
#include "core/plugins/parameter_parsing.h"
#include "gui/app.h"
#include "gui/panels.h"
#include "gui/script_events.h"
#include "gui/script_interpolate.h"
#include "gui/script_number.h"
#include "gui/script_pick.h"
#include "gui/script_settings.h"
#include "gui/view_along.h"

#include <adit/error.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

namespace adit::gui {
namespace {

std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    if (std::isspace(static_cast<unsigned char>(line[i]))) {
      ++i;
    } else if (line[i] == '#') {
      break;
    } else if (line[i] == '"') {
      const std::size_t end = line.find('"', i + 1);
      if (end == std::string::npos) throw Error("unclosed quote");
      out.push_back(line.substr(i + 1, end - i - 1));
      i = end + 1;
    } else {
      std::size_t end = i;
      while (end < line.size() && !std::isspace(static_cast<unsigned char>(line[end]))) ++end;
      out.push_back(line.substr(i, end - i));
      i = end;
    }
  }
  return out;
}

// "X,Y,Z" (a line query's end).
void point_of(const std::string& text, double (&point)[3]) {
  std::vector<std::string> cells;
  std::stringstream in(text);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (cells.size() != 3) throw Error("'" + text + "' is not a point X,Y,Z");
  for (int k = 0; k < 3; ++k) point[k] = script_number(cells[k]);
}

std::size_t index(const std::string& text) {
  const double value = script_number(text);
  if (value < 1 || value != std::floor(value)) throw Error("'" + text + "' is not a number from 1");
  return std::size_t(value) - 1;
}

Vec3 point(const std::vector<std::string>& t, std::size_t first) {
  if (t.size() < first + 3) throw Error("expected x y z");
  return {script_number(t[first]), script_number(t[first + 1]), script_number(t[first + 2])};
}

core::EntityId named(const App& app, const std::string& name,
                     std::optional<core::EntityKind> kind = {}) {
  for (core::EntityId id : app.document.ids())
    if (app.document.at(id).name == name && (!kind || app.document.at(id).kind() == *kind))
      return id;
  throw Error("no " + std::string(kind ? core::entity_kind_name(*kind) : "entity") + " named '" +
              name + "'");
}

std::string rest(const std::vector<std::string>& t, std::size_t first) {
  std::string text;
  for (std::size_t i = first; i < t.size(); ++i) text += (i > first ? " " : "") + t[i];
  return text;
}

void need(const std::vector<std::string>& t, std::size_t count, const char* usage) {
  if (t.size() < count) throw Error(std::string("usage: ") + usage);
}

void part(App& app, const std::string& plugin, const std::vector<std::string>& t) {
  need(t, 2, "extrude|skin|face SET[,SET...] [into EXCAVATION | new NAME] [param=value ...]");
  app.modelling.open_recipe_form(plugin, core::kNoEntity);
  RecipeForm& form = app.modelling.form;
  std::stringstream sets(t[1]);
  for (std::string name; std::getline(sets, name, ',');)
    form.inputs.push_back(named(app, name, core::EntityKind::PolylineSet));
  std::vector<std::string> assignments;
  for (std::size_t i = 2; i < t.size(); ++i) {
    if (t[i] == "open-ends") {
      form.close_ends = false;
    } else if ((t[i] == "into" || t[i] == "new") && i + 1 < t.size()) {
      if (t[i] == "into")
        form.excavation = named(app, t[i + 1], core::EntityKind::Excavation);
      else
        form.new_excavation = t[i + 1];
      ++i;
    } else {
      assignments.push_back(t[i]);
    }
  }
  const core::ComponentEntry* entry = app.registry.find(plugin);
  if (!entry) throw Error("the mesher '" + plugin + "' is not loaded");
  for (const std::string& a : assignments)
    core::apply_assignment(entry->parameters, form.values, a);
  const core::CreatedPart created = app.modelling.create_part();
  form.open = false;
  if (created.part == core::kNoEntity) throw Error(form.error);
  app.selected = created.excavation;
}

void draw(App& app, const std::vector<std::string>& t) {
  need(t, 2, "draw start|point|finish|cancel");
  WorkPlaneTool& tool = app.modelling.tool;
  const std::string& what = t[1];
  if (what == "start") {
    if (t.size() > 2) tool.closed = t[2] != "open";
    if (t.size() > 3) tool.name = t[3];
    tool.start();
  } else if (what == "point") {
    const Vec3 p = point(t, 2);
    const adit::Axes& axes = app.document.settings().axes;
    const Vec3 n = work_plane(tool.settings, axes).normal();
    // A click seen from 1 km above the point along the plane's normal; an
    // existing vertex within 1 cm of that line is snapped to.
    if (!tool.drawing()) throw Error("not drawing (draw start first)");
    const double pixels = tool.vertex_snap_angle;
    tool.vertex_snap_angle = 1e-5;
    const bool hit = tool.click(axes, p + 1000.0 * n, -1.0 * n, &app.document);
    tool.vertex_snap_angle = pixels;
    if (!hit) throw Error("the point's line misses the work plane");
  } else if (what == "finish") {
    app.selected = tool.finish(app.undo_stack, app.document);
  } else if (what == "cancel") {
    tool.cancel();
  } else {
    throw Error("usage: draw start|point|finish|cancel");
  }
}

// layer-set NAME param=value..., layer-show|layer-hide|layer-remove NAME:
// one undo step each, as the visuals panel does.
void layer_action(App& app, const std::vector<std::string>& t) {
  const std::string& verb = t[0];
  need(t, verb == "layer-set" ? 3 : 2,
       verb == "layer-set" ? "layer-set NAME param=value [...]"
                           : "layer-show|layer-hide|layer-remove NAME");
  const core::EntityId layer = named(app, t[1], core::EntityKind::VisualLayer);
  if (verb == "layer-show" || verb == "layer-hide") {
    app.undo_stack.push(core::SetVisualLayerCommand::visible(layer, verb == "layer-show"));
  } else if (verb == "layer-remove") {
    app.undo_stack.push(std::make_unique<core::RemoveEntityCommand>(layer));
    if (app.selected == layer) app.selected = core::kNoEntity;
  } else {
    const auto& data = std::get<core::VisualLayerData>(app.document.at(layer).data);
    const core::ComponentEntry* entry = app.registry.find(data.plugin);
    if (!entry)
      throw Error("the visualizer '" + data.plugin + "' of layer '" + t[1] + "' is not loaded");
    app.undo_stack.begin_macro("Set layer parameters");
    try {
      for (std::size_t i = 2; i < t.size(); ++i) {
        ParamValues values = data.parameters;
        core::apply_assignment(entry->parameters, values, t[i]);
        const std::string name = t[i].substr(0, t[i].find('='));
        app.undo_stack.push(
            std::make_unique<core::SetParameterCommand>(layer, name, values.all().at(name)));
      }
    } catch (...) {
      app.undo_stack.end_macro();
      throw;
    }
    app.undo_stack.end_macro();
  }
}

std::size_t error_count(const App& app) {
  std::size_t n = 0;
  for (const LogLine& line : app.log.lines()) n += line.level == LogLevel::Error ? 1 : 0;
  return n;
}

// line-query X0,Y0,Z0 X1,Y1,Z1 SAMPLES FIELD CSV_FILE [PNG_FILE]: evaluated
// on the worker (the runner waits for it); the files are written once it is
// done, and a failure then goes to the log.
void line_query_action(App& app, const std::vector<std::string>& t) {
  if (t.size() != 6 && t.size() != 7)
    throw Error("usage: line-query X0,Y0,Z0 X1,Y1,Z1 SAMPLES FIELD CSV_FILE [PNG_FILE]");
  if (!app.has_solution()) throw Error("line-query: there are no results (analyse first)");
  LineQueryState& state = app.line_query;
  point_of(t[1], state.start);
  point_of(t[2], state.end);
  const double samples = script_number(t[3]);
  if (samples != std::floor(samples) || samples < 2 || samples > 1e6)
    throw Error("line-query: SAMPLES must be a whole number from 2 to 1000000, got '" + t[3] + "'");
  state.samples = int(samples);
  state.field = t[4];
  const std::string csv = t[5], png = t.size() == 7 ? t[6] : "";
  const std::size_t errors_before = error_count(app);
  const bool started = app.run_line_query([&app, csv, png] {
    try {
      if (!graph_data(*app.line_query.result, app.line_query.field))
        app.log.info("line query: every point is inside an opening");
      app.write_line_query_csv(csv);
      if (!png.empty()) app.write_line_query_png(png, app.line_query.field);
    } catch (const std::exception& e) {
      app.log.error(std::string("line query: ") + e.what());
    }
  });
  if (!started || error_count(app) > errors_before) throw Error("line-query did not start (see the log)");
}

}  // namespace

ScriptEffect run_script_line(App& app, const std::string& line) {
  const std::vector<std::string> t = tokens(line);
  if (t.empty()) return ScriptEffect::Done;
  const std::string& verb = t[0];
  if (verb == "plane") {
    need(t, 3,
         "plane plan|north-south|east-west OFFSET [SPACING] | plane point-normal X Y Z NX NY NZ "
         "[SPACING]");
    const auto kind = parse_plane_kind(t[1]);
    if (!kind)
      throw Error("no work plane '" + t[1] + "' (plan, north-south, east-west, point-normal)");
    WorkPlaneSettings& s = app.modelling.tool.settings;
    s.kind = *kind;
    std::size_t next = 3;
    if (*kind == PlaneKind::PointNormal) {
      s.point = point(t, 2);
      s.normal = point(t, 5);
      if (!(dot(s.normal, s.normal) > 0)) throw Error("the normal must not be zero");
      next = 8;
    } else {
      s.offset = script_number(t[2]);
    }
    if (t.size() > next) s.spacing = script_number(t[next]);
  } else if (verb == "grid") {
    need(t, 2, "grid on|off");
    app.modelling.tool.show_grid = t[1] == "on";
  } else if (verb == "draw") {
    draw(app, t);
  } else if (verb == "polyline") {
    need(t, 4, "polyline NAME closed|open X Y Z; X Y Z; ...");
    TypedPolylineForm& typed = app.modelling.typed;
    typed = TypedPolylineForm{};
    typed.name = t[1];
    typed.closed = t[2] != "open";
    typed.text = rest(t, 3);
    for (char& c : typed.text)
      if (c == ';') c = '\n';
    const core::EntityId set = app.modelling.add_typed_polyline();
    if (set == core::kNoEntity) throw Error(typed.error);
    app.selected = set;
  } else if (verb == "select") {
    need(t, 2, "select NAME");
    app.selected = named(app, t[1]);
  } else if (verb == "move-vertex") {
    need(t, 7, "move-vertex SET POLYLINE VERTEX X Y Z");
    core::move_vertex(app.undo_stack, app.document, named(app, t[1], core::EntityKind::PolylineSet),
                      index(t[2]), index(t[3]), point(t, 4));
  } else if (verb == "insert-vertex") {
    need(t, 4, "insert-vertex SET POLYLINE AFTER");
    core::insert_vertex(app.undo_stack, app.document,
                        named(app, t[1], core::EntityKind::PolylineSet), index(t[2]), index(t[3]));
  } else if (verb == "delete-vertex") {
    need(t, 4, "delete-vertex SET POLYLINE VERTEX");
    core::delete_vertex(app.undo_stack, app.document,
                        named(app, t[1], core::EntityKind::PolylineSet), index(t[2]), index(t[3]));
  } else if (verb == "extrude") {
    part(app, "adit.mesher.extrusion", t);
  } else if (verb == "skin") {
    part(app, "adit.mesher.skin", t);
  } else if (verb == "face") {
    part(app, core::kFacerId, t);
  } else if (verb == "show") {
    need(t, 2, "show new-polyline|draw|extrude|skin|face [SET] | show shortcuts|scripting|line-query|interpolate");
    const core::EntityId set =
        t.size() > 2 ? named(app, t[2], core::EntityKind::PolylineSet) : app.selected;
    if (t[1] == "new-polyline")
      app.modelling.typed.open = true;
    else if (t[1] == "draw")
      app.modelling.draw_window_open = true;
    else if (t[1] == "extrude")
      app.modelling.open_recipe_form("adit.mesher.extrusion", set);
    else if (t[1] == "skin")
      app.modelling.open_recipe_form("adit.mesher.skin", set);
    else if (t[1] == "face")
      app.modelling.open_recipe_form(core::kFacerId, set);
    else if (t[1] == "shortcuts")
      open_help(HelpTopic::Shortcuts);
    else if (t[1] == "scripting")
      open_help(HelpTopic::Scripting);
    else if (t[1] == "line-query")
      app.line_query.open = true;
    else if (t[1] == "interpolate")
      app.interpolate.open = true;
    else
      throw Error("nothing to show called '" + t[1] + "'");
  } else if (verb == "undo") {
    app.undo();
  } else if (verb == "redo") {
    app.redo();
  } else if (verb == "rebuild") {
    app.modelling.rebuild_meshes(app.worker);
    app.worker.wait();
  } else if (verb == "fit") {
    app.viewport.request_fit();
  } else if (verb == "view" && t.size() == 3 && t[1] == "along") {
    view_along_cutting_plane(app, t[2]);
  } else if (verb == "scale-bar") {
    if (t.size() != 2 || (t[1] != "on" && t[1] != "off")) throw Error("usage: scale-bar on|off");
    app.viewport.set_scale_bar(t[1] == "on");
  } else if (verb == "title") {
    need(t, 2, "title TEXT... | title off");
    app.viewport.set_picture_title(t.size() == 2 && t[1] == "off" ? "" : rest(t, 1));
  } else if (verb == "projection") {
    need(t, 2, "projection ortho|perspective");
    if (t[1] != "ortho" && t[1] != "perspective")
      throw Error("usage: projection ortho|perspective");
    app.viewport.set_projection(t[1] == "ortho" ? render::Projection::Orthographic
                                                : render::Projection::Perspective);
  } else if (verb == "view") {
    need(t, 2, "view plan|north|east|south|west|iso | view along LAYER");
    const auto preset = render::parse_view(t[1]);
    if (!preset) throw Error("no view '" + t[1] + "'");
    app.viewport.set_view(*preset);
  } else if (verb == "orbit") {
    need(t, 3, "orbit YAW PITCH (degrees)");
    constexpr double kRadians = 3.14159265358979323846 / 180.0;
    app.viewport.orbit(float(script_number(t[1]) * kRadians), float(script_number(t[2]) * kRadians));
  } else if (verb == "zoom") {
    need(t, 2, "zoom FACTOR");
    const double factor = script_number(t[1]);
    if (!(factor > 0)) throw Error("the zoom factor must be above 0");
    app.viewport.zoom(float(factor));
  } else if (verb == "layer") {
    need(t, 2, "layer PLUGIN[:name=value,...]");
    app.add_visual_layer(render::parse_layer_spec(t[1]));
  } else if (verb == "layer-set" || verb == "layer-show" || verb == "layer-hide" ||
             verb == "layer-remove") {
    layer_action(app, t);
    return ScriptEffect::Yield;
  } else if (verb == "events") {
    run_events_line(app, t);
    return ScriptEffect::Yield;
  } else if (verb == "analyse") {
    if (t.size() > 2 || (t.size() == 2 && t[1] != "force")) throw Error("usage: analyse [force]");
    app.run_analysis(t.size() == 2);
    return ScriptEffect::StartedAnalysis;
  } else if (verb == "set") {
    need(t, 2, "set KEY=VALUE");
    if (t[1].find('=') == std::string::npos) throw Error("usage: set KEY=VALUE");
    set_model_value(app, rest(t, 1));
    return ScriptEffect::Yield;
  } else if (verb == "save") {
    if (t.size() > 2) throw Error("usage: save [FILE.adit]");
    const std::string target = t.size() == 2 ? t[1] : app.path;
    if (target.empty()) throw Error("the model has no file yet: save FILE.adit");
    const std::size_t errors_before = error_count(app);
    app.save_as(target);
    if (error_count(app) > errors_before) throw Error("cannot save " + target + " (see the log)");
  } else if (verb == "quit") {
    if (app.dirty()) throw Error("quit: the model has unsaved changes (save it first)");
    return ScriptEffect::Quit;
  } else if (verb == "line-query") {
    line_query_action(app, t);
  } else if (verb == "interpolate") {
    run_interpolate_line(app, t);
  } else if (verb == "pick") {
    run_pick_line(app, t);
  } else if (verb == "export-results") {
    need(t, 2, "export-results FOLDER");
    app.export_results(rest(t, 1));
  } else if (verb == "picture") {
    need(t, 2, "picture FILE.png [WIDTH HEIGHT]");
    int width = 0, height = 0;
    if (t.size() >= 4) {
      width = int(script_number(t[2]));
      height = int(script_number(t[3]));
    }
    app.save_picture(t[1], width, height);
  } else {
    throw Error("unknown action '" + verb + "'");
  }
  return ScriptEffect::Done;
}

void run_script(App& app, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read the script '" + path + "'");
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    try {
      run_script_line(app, line);
    } catch (const std::exception& e) {
      throw Error(path + ":" + std::to_string(number) + ": " + e.what());
    }
  }
}

}  // namespace adit::gui
