// The quadtree facer plugin.
#include "quadtree_facer.h"

#include <adit/plugin.h>

ADIT_PLUGIN("adit.quadtree_facer", "Quadtree facer", "1.0.0", "mesher") {
  registrar.add<adit::facer::QuadtreeFacer>();
}
