#include "bem_solver.h"

#include <adit/plugin.h>

ADIT_PLUGIN("adit.bem_solver", "Boundary-element stress solver", "1.1.0", "solver") {
  registrar.add<adit::bem::BemSolver>();
}
