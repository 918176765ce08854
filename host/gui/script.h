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
//   picture FILE.png [WIDTH HEIGHT]              View > Save picture (at the next frame)
//   layer PLUGIN[:name=value,...]                Visuals > Add layer, with parameters
//   show new-polyline|draw|extrude|skin|face [SET]   open that window (as the menu does)
#pragma once

#include <string>

namespace adit::gui {

class App;

// Runs every line; throws adit::Error "FILE:LINE: ..." at the first that
// fails (the actions before it stay done).
void run_script(App& app, const std::string& path);
// One line (without the file name in errors).
void run_script_line(App& app, const std::string& line);

}  // namespace adit::gui
