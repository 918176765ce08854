#include "tetrahedralization.h"

#include <adit/error.h>

#define TETLIBRARY
#include <tetgen.h>

namespace adit::delaunay_linear {

Tetrahedralization delaunay_tetrahedralization(const std::vector<Vec3>& points, const std::string& component) {
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(points.size());
  in.pointlist = new REAL[3 * points.size()];  // tetgenio frees it
  for (std::size_t i = 0; i < points.size(); ++i) {
    in.pointlist[3 * i] = points[i].x;
    in.pointlist[3 * i + 1] = points[i].y;
    in.pointlist[3 * i + 2] = points[i].z;
  }
  // Q: quiet; z: indices from 0; n: neighbours. No p or q, so no Steiner points.
  char switches[] = "Qzn";
  try {
    tetrahedralize(switches, &in, &out);
  } catch (int code) {
    throw Error(component + ": TetGen could not tetrahedralize the points (error " + std::to_string(code) +
                "); are they all coplanar?");
  }
  if (out.numberoftetrahedra <= 0)
    throw Error(component + ": the points span no volume (all coplanar or collinear): no tetrahedra");
  if (out.numberofpoints != in.numberofpoints)
    throw Error(component + ": TetGen kept " + std::to_string(out.numberofpoints) + " of " +
                std::to_string(in.numberofpoints) + " points");
  Tetrahedralization result;
  result.tetrahedra.resize(out.numberoftetrahedra);
  result.neighbours.resize(out.numberoftetrahedra);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
    for (int i = 0; i < 4; ++i) {
      result.tetrahedra[t][i] = out.tetrahedronlist[4 * t + i];
      const int n = out.neighborlist[4 * t + i];
      result.neighbours[t][i] = n >= 0 && n < out.numberoftetrahedra ? n : -1;
    }
  return result;
}

}  // namespace adit::delaunay_linear
