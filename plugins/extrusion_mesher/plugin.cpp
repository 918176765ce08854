// The extrusion mesher plugin.
#include "extrusion_mesher.h"

#include <adit/plugin.h>

ADIT_PLUGIN("adit.extrusion_mesher", "Extrusion mesher", "1.0.0", "mesher") {
  registrar.add<adit::extrusion::ExtrusionMesher>();
}
