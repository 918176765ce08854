#include "principal_stress.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace adit::bem {

Principal principal_stresses(const std::array<double, 6>& s) {
  Eigen::Matrix3d m;
  m << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m);  // ascending
  const double rad_to_deg = 180.0 / 3.14159265358979323846;
  Principal p;
  for (int k = 0; k < 3; ++k) {
    const int col = 2 - k;
    Eigen::Vector3d v = eig.eigenvectors().col(col).normalized();
    if (v.z() > 0 || (v.z() == 0 && (v.y() < 0 || (v.y() == 0 && v.x() < 0)))) v = -v;
    p.value[k] = eig.eigenvalues()(col);
    p.direction[k] = {v.x(), v.y(), v.z()};
    p.plunge[k] = std::asin(std::min(1.0, -v.z())) * rad_to_deg;
    const double horizontal = std::hypot(v.x(), v.y());
    double trend = horizontal < 1e-12 ? 0.0 : std::atan2(v.x(), v.y()) * rad_to_deg;
    if (trend < 0) trend += 360.0;
    if (trend >= 360.0) trend -= 360.0;
    p.trend[k] = trend;
  }
  return p;
}

}  // namespace adit::bem
