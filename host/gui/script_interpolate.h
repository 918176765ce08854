// The script's `interpolate` line: Analysis > Interpolate, filled and run.
//
//   interpolate SOURCE --field NAME [--plugin ID] [--param name=value]...
//               [--grid ox,oy,oz,sx,sy,sz,nx,ny,nz] [--as NAME]
//
// SOURCE is a dataset of the document or a CSV file of samples (x, y, z and
// the field's column, as `adit interpolate` reads). Without --grid the grid
// is the samples' box with 32 cells along its longest side. The next line
// waits for the result dataset (interpolate_form.h names it).
#pragma once

#include <string>
#include <vector>

namespace adit::gui {

class App;

// t: the line's tokens, t[0] == "interpolate". Throws adit::Error with the
// usage or the reason the run did not start.
void run_interpolate_line(App& app, const std::vector<std::string>& t);

}  // namespace adit::gui
