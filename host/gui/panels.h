// The ImGui parts of the desktop program, one file each. All take the App
// and draw into the current frame.
#pragma once

namespace adit::core {
struct Entity;
}

namespace adit::gui {

class App;
class Viewport;

void draw_layout(App& app);          // layout.cpp: places every panel
void draw_main_menu(App& app);       // menus.cpp
void handle_shortcuts(App& app);     // menus.cpp
void draw_document_tree(App& app);   // document_tree.cpp
void draw_properties(App& app);      // properties_panel.cpp
void draw_log_panel(App& app);       // log_panel.cpp
void draw_dialogs(App& app);         // dialogs.cpp
void draw_plugins_window(App& app, bool* open);  // plugins_window.cpp
enum class HelpTopic { Shortcuts, Scripting };
void open_help(HelpTopic topic);  // help_window.cpp: Help > Keyboard shortcuts / Scripting
void draw_help_windows();          // the ones open
void draw_visuals_panel(App& app);   // visuals_panel.cpp
void draw_pick_panel(App& app);      // visuals_panel.cpp: values at the picked point
void draw_seismic_panel(App& app);   // seismic_panel.cpp: event catalogues, the picked event
void draw_criterion_settings(App& app);  // criterion_panel.cpp: the material's failure criterion
void draw_envelope_window(App& app);     // criterion_panel.cpp: its envelope and the picked Mohr circle
void draw_line_query_window(App& app);  // line_query_window.cpp: Analysis > Line query
void draw_interpolate_window(App& app);  // interpolate_window.cpp: Analysis > Interpolate
void draw_check_panel(App& app);         // check_panel.cpp: the last mesh check and its defects
void draw_model_errors_window(App& app);  // model_errors_window.cpp: errors the model opened with
void draw_check_menu_items(App& app);    // check_panel.cpp: Geometry > Check meshes, Reorient normals
void draw_quality_menu(App& app);        // check_panel.cpp: View > Colour by quality
void draw_modelling_menu_items(App& app);  // modelling_panel.cpp: Geometry > New polyline, Draw, Extrude...
void draw_modelling_windows(App& app);     // modelling_panel.cpp: their forms
void draw_polyline_editor(App& app, const core::Entity& set);  // polyline_editor.cpp: vertices of a set
void draw_modelling_overlay(App& app, Viewport& viewport);     // viewport_overlay.cpp: work plane, handles

}  // namespace adit::gui
