// Points of a failure envelope for plotting it in the sigma1-sigma3 plane
// (the desktop program's criterion panel) and the failure circle of a
// picked stress state in the Mohr plane. Compression positive, MPa.
#pragma once

#include <adit/failure_criterion.h>

#include <vector>

namespace adit::core {

// The most tensile sigma3 on the envelope: where it meets sigma1 = sigma3 or
// ends (f turns NaN). Searched down from 0 to -search_depth, then bisected
// to rounding; returns -search_depth when the envelope reaches that far
// (Mohr-Coulomb with phi = 0), NaN when f(0) itself is undefined.
double tensile_limit(const FailureEnvelope& envelope, double search_depth = 1e6);

//   sigma3, sigma1  #samples points of the envelope, sigma3 from the tensile
//                   limit (or -sigma3_max if it lies further) to sigma3_max
struct EnvelopeCurve {
  std::vector<double> sigma3, sigma1;
};
EnvelopeCurve envelope_curve(const FailureEnvelope& envelope, double sigma3_max, int samples = 200);

// The state's Mohr circle and the failure circle with the same centre.
struct MohrCircles {
  double centre = 0.0;          // (sigma1 + sigma3) / 2
  double radius = 0.0;          // S = (sigma1 - sigma3) / 2
  double failure_radius = 0.0;  // S_max (failure_circle_radius)
};
MohrCircles mohr_circles(const FailureEnvelope& envelope, double sigma1, double sigma3);

}  // namespace adit::core
