// Scattered samples for the interpolator tests: deterministic points in a
// box, Franke's 3D test function (the 3D extension used by Renka's QSHEP3D
// tests, smooth with two peaks and a dip on [0,1]^3) and an RMS error.
#pragma once

#include <adit/geometry.h>
#include <adit/interpolator.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

namespace adit::test {

// n points spread over [lo, lo + size]^3 by a fixed linear congruential sequence.
inline std::vector<Vec3> scattered_points(std::size_t n, Vec3 lo = {0, 0, 0}, double size = 1.0,
                                          std::uint64_t seed = 12345) {
  std::uint64_t state = seed * 0x9E3779B97F4A7C15ull + 1;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / static_cast<double>(1ull << 53);
  };
  std::vector<Vec3> points(n);
  for (Vec3& p : points) {
    const double x = next(), y = next(), z = next();
    p = lo + size * Vec3{x, y, z};
  }
  return points;
}

inline double franke3d(const Vec3& p) {
  const double x = 9 * p.x, y = 9 * p.y, z = 9 * p.z;
  return 0.75 * std::exp(-((x - 2) * (x - 2) + (y - 2) * (y - 2) + (z - 2) * (z - 2)) / 4) +
         0.75 * std::exp(-(x + 1) * (x + 1) / 49 - (y + 1) / 10 - (z + 1) / 10) +
         0.5 * std::exp(-((x - 7) * (x - 7) + (y - 3) * (y - 3) + (z - 5) * (z - 5)) / 4) -
         0.2 * std::exp(-(x - 4) * (x - 4) - (y - 7) * (y - 7) - (z - 5) * (z - 5));
}

inline double linear_field(const Vec3& p) { return 2.0 + 0.5 * p.x - 1.5 * p.y + 0.75 * p.z; }

inline std::vector<double> sampled(const std::vector<Vec3>& points, const std::function<double(const Vec3&)>& f,
                                   Vec3 offset = {}) {
  std::vector<double> values;
  for (const Vec3& p : points) values.push_back(f(p - offset));
  return values;
}

// A lattice of m^3 points over [lo, hi]^3.
inline std::vector<Vec3> lattice(int m, double lo, double hi, Vec3 offset = {}) {
  std::vector<Vec3> points;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k)
        points.push_back(offset + Vec3{lo + (hi - lo) * i / (m - 1), lo + (hi - lo) * j / (m - 1),
                                       lo + (hi - lo) * k / (m - 1)});
  return points;
}

inline double max_error(const Interpolant& s, const std::vector<Vec3>& at, const std::function<double(const Vec3&)>& f,
                        Vec3 offset = {}) {
  double worst = 0;
  for (const Vec3& p : at) worst = std::max(worst, std::abs(s.value(p) - f(p - offset)));
  return worst;
}

inline double rms_error(const Interpolant& s, const std::vector<Vec3>& at, const std::function<double(const Vec3&)>& f) {
  double sum = 0;
  for (const Vec3& p : at) sum += (s.value(p) - f(p)) * (s.value(p) - f(p));
  return std::sqrt(sum / static_cast<double>(at.size()));
}

class CancelledProgress final : public Progress {
 public:
  void report(double, const std::string&) override {}
  bool cancelled() const override { return true; }
};

}  // namespace adit::test
