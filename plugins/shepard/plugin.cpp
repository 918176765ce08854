#include "inverse_distance.h"
#include "quadratic_shepard.h"

#include <adit/plugin.h>

ADIT_PLUGIN("adit.shepard", "Shepard interpolation (inverse distance, modified quadratic)", "1.0.0",
            "interpolator") {
  registrar.add<adit::shepard::InverseDistance>();
  registrar.add<adit::shepard::QuadraticShepard>();
}
