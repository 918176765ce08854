#include "hardy_multiquadric.h"

#include <adit/plugin.h>

ADIT_PLUGIN("adit.hardy_multiquadric", "Hardy multiquadric interpolation", "1.0.0", "interpolator") {
  registrar.add<adit::hardy_multiquadric::HardyMultiquadric>();
}
