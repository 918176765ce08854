#include "generalized_hoek_brown.h"

#include <adit/plugin.h>

ADIT_PLUGIN("adit.generalized_hoek_brown", "Generalized Hoek-Brown failure criterion (2002)", "1.0.0",
            "failure-criterion") {
  registrar.add<adit::generalized_hoek_brown::GeneralizedHoekBrown>();
}
