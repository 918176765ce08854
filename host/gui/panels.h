// The ImGui parts of the desktop program, one file each. All take the App
// and draw into the current frame.
#pragma once

namespace adit::gui {

class App;

void draw_layout(App& app);          // layout.cpp: places every panel
void draw_main_menu(App& app);       // menus.cpp
void handle_shortcuts(App& app);     // menus.cpp
void draw_document_tree(App& app);   // document_tree.cpp
void draw_properties(App& app);      // properties_panel.cpp
void draw_log_panel(App& app);       // log_panel.cpp
void draw_dialogs(App& app);         // dialogs.cpp
void draw_plugins_window(App& app, bool* open);  // plugins_window.cpp
void draw_visuals_panel(App& app);   // visuals_panel.cpp
void draw_pick_panel(App& app);      // visuals_panel.cpp: values at the picked point
void draw_criterion_settings(App& app);  // criterion_panel.cpp: the material's failure criterion
void draw_envelope_window(App& app);     // criterion_panel.cpp: its envelope and the picked Mohr circle

}  // namespace adit::gui
