// Closed-form elastic fields used as truth (tension positive, MPa, m), from
// /work/shared/reference/bem-verification.md.
#pragma once

#include <adit/geometry.h>

#include <array>

namespace adit::bem::test {

using Sym = std::array<double, 6>;  // xx, yy, zz, xy, yz, zx

struct ElasticField {
  Sym stress;         // total
  Vec3 displacement;  // perturbation
};

// Sphere of radius a at the origin, far field sigma_zz = T (Southwell & Gough,
// Goodier). Point x outside the sphere.
ElasticField sphere_uniaxial_z(double a, double T, double E, double nu, Vec3 x);

// Sphere under a general far field (tension positive): superposition of
// uniaxial cases in the principal frame of the far field.
ElasticField sphere_general(double a, const Sym& far, double E, double nu, Vec3 x);

// Kirsch: long circular tunnel along z, radius a, far field S along x plus
// sigma_zz_inf; plane strain. Point (x, y) outside the hole.
Sym kirsch_x(double a, double S, double szz_inf, double nu, Vec3 x);

}  // namespace adit::bem::test
