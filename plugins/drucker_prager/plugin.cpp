#include "drucker_prager.h"

#include <adit/plugin.h>

ADIT_PLUGIN("adit.drucker_prager", "Drucker-Prager failure criterion (matched to Mohr-Coulomb)",
            "1.0.0", "failure-criterion") {
  registrar.add<adit::drucker_prager::DruckerPrager>();
}
