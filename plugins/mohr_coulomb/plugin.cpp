#include "mohr_coulomb.h"

#include <adit/plugin.h>

ADIT_PLUGIN("adit.mohr_coulomb", "Mohr-Coulomb failure criterion", "1.0.0", "failure-criterion") {
  registrar.add<adit::mohr_coulomb::MohrCoulomb>();
}
