// Help > Keyboard shortcuts and Help > Scripting: what the desktop program
// answers to, and the script actions of `adit-gui --script` (the full
// description with examples is docs/scripting.md).
#include "gui/panels.h"

#include <imgui.h>

#include <iterator>

namespace adit::gui {
namespace {

struct HelpRow {
  const char* keys;
  const char* action;
};

constexpr HelpRow kShortcuts[] = {
    {"Ctrl+O", "open a model"},
    {"Ctrl+S", "save the model"},
    {"Ctrl+Q", "quit (asks about unsaved changes)"},
    {"Ctrl+Z / Ctrl+Shift+Z, Ctrl+Y", "undo / redo"},
    {"F5", "run the analysis"},
    {"Ctrl+K", "check the meshes"},
    {"1 - 6", "views: plan, north, east, south, west (orthographic), iso (perspective)"},
    {"V", "view along the selected cutting plane (orthographic)"},
    {"O", "orthographic / perspective"},
    {"F", "fit the view to the model"},
    {"W", "wireframe on / off"},
    {"left drag", "orbit"},
    {"right or middle drag", "pan"},
    {"wheel", "zoom"},
    {"click", "pick a point (stresses, trends and plunges, Mohr circle), an event or a sensor"},
    {"Enter / Escape / Backspace", "while drawing: finish / cancel / remove the last point"},
};

constexpr HelpRow kScriptActions[] = {
    {"analyse [force]", "Analysis > Run; the next line waits for results"},
    {"set KEY=VALUE", "a material.* or field_stress.* value (--set)"},
    {"view PRESET | view along LAYER", "plan, north, east, south, west, iso; a cutting plane"},
    {"projection ortho|perspective", "the camera's projection"},
    {"fit | orbit YAW PITCH | zoom FACTOR", "move the camera (degrees; factor > 1 closer)"},
    {"layer PLUGIN[:name=value,...]", "add a visual layer"},
    {"layer-set NAME param=value ...", "change a layer's parameters"},
    {"layer-show | layer-hide | layer-remove NAME", "show, hide or remove a layer"},
    {"picture FILE.png [WIDTH HEIGHT]", "save the view as a picture"},
    {"title TEXT | title off, scale-bar on|off", "a title on pictures; a scale bar (ortho views)"},
    {"interpolate SOURCE --field NAME [--plugin ID] ...", "Analysis > Interpolate onto a grid dataset"},
    {"pick X Y Z", "click what is shown straight above X Y Z: a point, an event or a sensor"},
    {"save [FILE.adit]", "save the model"},
    {"quit", "end the script and the program"},
    {"plane, draw, polyline, extrude, skin, face ...", "modelling (docs/scripting.md)"},
};

void rows(const char* id, const HelpRow* first, const HelpRow* last) {
  if (!ImGui::BeginTable(id, 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) return;
  for (const HelpRow* row = first; row != last; ++row) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextUnformatted(row->keys);
    ImGui::TableSetColumnIndex(1);
    ImGui::TextUnformatted(row->action);
  }
  ImGui::EndTable();
}

bool shortcuts_open = false, scripting_open = false;

void draw_help_window(HelpTopic topic, bool* open) {
  // Side by side when both are open, clear of the axis triad (bottom left).
  const bool shortcuts = topic == HelpTopic::Shortcuts;
  ImGui::SetNextWindowPos(ImVec2(shortcuts ? 340.0f : 560.0f, shortcuts ? 60.0f : 300.0f),
                          ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(shortcuts ? 560.0f : 700.0f, 0), ImGuiCond_FirstUseEver);
  const char* title = shortcuts ? "Keyboard shortcuts" : "Scripting";
  if (!ImGui::Begin(title, open)) {
    ImGui::End();
    return;
  }
  if (shortcuts) {
    rows("shortcuts", std::begin(kShortcuts), std::end(kShortcuts));
  } else {
    ImGui::TextWrapped(
        "adit-gui MODEL --script FILE runs these actions a line at a time, each after the work "
        "the one before started. docs/scripting.md describes each with examples.");
    rows("script_actions", std::begin(kScriptActions), std::end(kScriptActions));
  }
  ImGui::End();
}

}  // namespace

void open_help(HelpTopic topic) {
  (topic == HelpTopic::Shortcuts ? shortcuts_open : scripting_open) = true;
}

void draw_help_windows() {
  if (shortcuts_open) draw_help_window(HelpTopic::Shortcuts, &shortcuts_open);
  if (scripting_open) draw_help_window(HelpTopic::Scripting, &scripting_open);
}

}  // namespace adit::gui
