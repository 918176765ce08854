#include "polyharmonic_spline.h"

#include <adit/plugin.h>

ADIT_PLUGIN("adit.polyharmonic_spline", "Thin-plate / polyharmonic spline interpolation", "1.0.0", "interpolator") {
  registrar.add<adit::polyharmonic_spline::PolyharmonicSpline>();
}
