// The skin mesher plugin.
#include "skin_mesher.h"

#include <adit/plugin.h>

ADIT_PLUGIN("adit.skin_mesher", "Skin mesher", "1.0.0", "mesher") {
  registrar.add<adit::skin::SkinMesher>();
}
