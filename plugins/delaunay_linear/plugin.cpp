#include "delaunay_linear.h"

#include <adit/plugin.h>

ADIT_PLUGIN("adit.delaunay_linear", "Linear interpolation on a Delaunay tetrahedralization", "1.0.0",
            "interpolator") {
  registrar.add<adit::delaunay_linear::DelaunayLinear>();
}
