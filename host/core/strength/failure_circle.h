// The failure circle of a criterion at a given mean stress: the Mohr circle
// centred at p = (sigma1 + sigma3) / 2 that touches the failure envelope.
//
// For a criterion written as sigma1 = f(sigma3), a Mohr circle with extremes
// (sigma1, sigma3) is at failure exactly when sigma1 = f(sigma3), and the Mohr
// envelope tau(sigma_n) is the envelope of those circles. So the failure
// circle at mean p has the radius S_max that solves
//     p + S_max = f(p - S_max).
// (Check: Mohr-Coulomb f = q + k sigma3 gives S_max = c cos(phi) + p sin(phi).)
// Stresses are compression positive, MPa.
#pragma once

#include <adit/failure_criterion.h>

namespace adit::core {

// S_max at mean stress p: the envelope's closed form when it has one,
// otherwise failure_circle_radius_numerical. Returns 0 when the hydrostatic
// point (p, p) is on or beyond the envelope, +inf when the envelope never
// closes (f(p) infinite), NaN when no radius can be found (p is NaN, or the
// criterion breaks the contract that f is non-decreasing).
double failure_circle_radius(const FailureEnvelope& envelope, double p);

// Always numerical, whatever the envelope offers: bracketing, then TOMS 748
// (Alefeld, Potra and Shi; Boost.Math) on g(S) = f(p - S) - (p + S).
// g is strictly decreasing when f is non-decreasing, so the root is unique.
// Where f returns NaN (below the criterion's tensile limit or cutoff) the
// circle is limited by the end of the envelope: the result is then the
// largest radius whose sigma3 = p - S still lies on the envelope.
double failure_circle_radius_numerical(const FailureEnvelope& envelope, double p);

}  // namespace adit::core
