#include "hoek_brown.h"

#include <adit/plugin.h>

ADIT_PLUGIN("adit.hoek_brown", "Hoek-Brown failure criterion (original)", "1.0.0", "failure-criterion") {
  registrar.add<adit::hoek_brown::HoekBrown>();
}
