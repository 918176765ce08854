// `adit-gui --script FILE`: modelling actions read from a file, one a line,
// run through the same App and Modelling actions the menus and the
// viewport use (for screenshots and tests). Names with spaces go in double
// quotes; '#' starts a comment; vertex and polyline numbers count from 1.
//
//   plane plan|north-south|east-west OFFSET [SPACING]   the work plane and grid
//   plane point-normal X Y Z NX NY NZ [SPACING]
//   grid on|off                                  show the grid when not drawing
//   draw start [closed|open] [NAME]              Geometry > Draw polyline
//   draw point X Y Z    a click on the work plane where it meets the line
//                       through X Y Z along the plane's normal (snapped)
//   draw finish | draw cancel
//   polyline NAME closed|open X Y Z; X Y Z; ...  Geometry > New polyline
//   select NAME                                  the entity of that name
//   move-vertex SET POLYLINE VERTEX X Y Z
//   insert-vertex SET POLYLINE AFTER | delete-vertex SET POLYLINE VERTEX
//   extrude|skin|face SET[,SET...] [into EXCAVATION | new NAME] [open-ends] [param=value ...]
//                       (an extrusion of one closed contour gets end faces unless open-ends)
//   undo | redo | rebuild | fit | view PRESET
//   view along LAYER     straight at a cutting plane layer, orthographic
//   projection ortho|perspective   (view presets: plan and horizontal ortho, iso perspective)
//   orbit YAW PITCH      degrees (yaw about the up axis, pitch about the screen's right)
//   zoom FACTOR          > 1 moves closer
//   picture FILE.png [WIDTH HEIGHT]              View > Save picture (at the next frame)
//   title TEXT... | title off                    a title on the pictures that follow
//   scale-bar on|off                             View > Scale bar (orthographic views)
//   layer PLUGIN[:name=value,...]                Visuals > Add layer, with parameters
//   layer-set NAME param=value [...] | layer-show NAME | layer-hide NAME | layer-remove NAME
//   show new-polyline|draw|extrude|skin|face [SET]   open that window (as the menu does)
//   show shortcuts|scripting                     Help > Keyboard shortcuts / Scripting
//   show line-query                              Analysis > Line query (its last evaluation)
//   events [DATASET] time|magnitude|colour|size|density|play|pause|advance|pick ...
//                        the Seismic window's controls (script_events.h)
//   analyse [force]      Analysis > Run (force: solve a mesh the check refuses)
//   set KEY=VALUE        a material.* or field_stress.* value, as `adit solve --set`
//   line-query X0,Y0,Z0 X1,Y1,Z1 SAMPLES FIELD CSV_FILE [PNG_FILE]
//                        Analysis > Line query: every field as CSV, FIELD's graph as PNG
//   export-results FOLDER   File > Export results (walls.vtu, NAME.vti, picked.csv)
//   interpolate SOURCE --field NAME [--plugin ID] [--param k=v]... [--grid ...] [--as NAME]
//                        Analysis > Interpolate (script_interpolate.h)
//   show interpolate     its window
//   pick X Y Z           a click straight above X Y Z: a point, event or sensor (script_pick.h)
//   save [FILE.adit]     File > Save (As)
//   quit                 end the script and the program (refused with unsaved changes)
//
// docs/scripting.md describes every action with examples. Run from the
// frame loop by ScriptRunner (script_runner.h), which waits for the work a
// line starts before the next.
#pragma once

#include <string>

namespace adit::gui {

class App;

// What a line started that the runner must let the frame loop see to.
enum class ScriptEffect {
  Done,             // finished (or waiting on the worker / a picture)
  Yield,            // changed what the next frame's tick follows (far field...)
  StartedAnalysis,  // the results must be there once the worker is idle
  Quit,
};

// Runs every line at once, without waiting for frames (modelling scripts in
// tests); throws adit::Error "FILE:LINE: ..." at the first that fails (the
// actions before it stay done).
void run_script(App& app, const std::string& path);
// One line (without the file name in errors).
ScriptEffect run_script_line(App& app, const std::string& line);

}  // namespace adit::gui
