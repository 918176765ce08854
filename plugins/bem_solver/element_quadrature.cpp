#include "element_quadrature.h"

#include <adit/error.h>

namespace adit::bem {

QuadratureSettings make_quadrature_settings(int singular_points, double near_ratio, double mid_ratio,
                                            double far_ratio) {
  if (!(near_ratio > 0 && near_ratio <= mid_ratio && mid_ratio <= far_ratio))
    throw Error("quadrature distances must satisfy 0 < near_field_ratio <= 7-point ratio <= 1-point ratio");
  QuadratureSettings s;
  s.singular_points = singular_points;
  s.near_ratio = near_ratio;
  s.mid_ratio = mid_ratio;
  s.far_ratio = far_ratio;
  s.duffy = duffy_rule(singular_points);
  return s;
}

}  // namespace adit::bem
