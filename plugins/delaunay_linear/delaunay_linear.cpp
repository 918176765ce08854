#include "delaunay_linear.h"

#include <adit/interpolation/scattered_data.h>
#include "tetrahedralization.h"

#include <adit/parameter_reading.h>

#include <array>
#include <limits>

namespace adit::delaunay_linear {

namespace {
constexpr double kInsideTolerance = -1e-12;  // barycentric coordinates this negative still count as inside

// Barycentric coordinates in one tetrahedron: l1..l3 = inverse * (p - v0), l0 = 1 - l1 - l2 - l3.
struct TetFrame {
  Vec3 origin;
  std::array<double, 9> inverse;  // row-major; all zero for a flat tetrahedron
  std::array<double, 4> coordinates(const Vec3& p) const {
    const Vec3 d = p - origin;
    const double l1 = inverse[0] * d.x + inverse[1] * d.y + inverse[2] * d.z;
    const double l2 = inverse[3] * d.x + inverse[4] * d.y + inverse[5] * d.z;
    const double l3 = inverse[6] * d.x + inverse[7] * d.y + inverse[8] * d.z;
    return {1.0 - l1 - l2 - l3, l1, l2, l3};
  }
};

TetFrame frame(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 e1 = b - a, e2 = c - a, e3 = d - a;
  // Rows of the inverse of [e1 e2 e3] (columns) are the cross products over the determinant.
  const Vec3 r1 = cross(e2, e3), r2 = cross(e3, e1), r3 = cross(e1, e2);
  const double det = dot(e1, r1);
  TetFrame f{a, {}};
  if (det == 0) return f;
  const double s = 1.0 / det;
  f.inverse = {s * r1.x, s * r1.y, s * r1.z, s * r2.x, s * r2.y, s * r2.z, s * r3.x, s * r3.y, s * r3.z};
  return f;
}

class DelaunayInterpolant : public Interpolant {
 public:
  DelaunayInterpolant(interpolation::ScatteredData data, Tetrahedralization mesh, Progress& progress)
      : data_(std::move(data)), mesh_(std::move(mesh)), tet_at_point_(data_.size(), -1) {
    const std::vector<Vec3>& p = data_.points();
    frames_.reserve(mesh_.tetrahedra.size());
    for (std::size_t t = 0; t < mesh_.tetrahedra.size(); ++t) {
      if (t % 8192 == 0) {
        progress.check();
        progress.report(static_cast<double>(t) / mesh_.tetrahedra.size(), "preparing point location");
      }
      const auto& v = mesh_.tetrahedra[t];
      frames_.push_back(frame(p[v[0]], p[v[1]], p[v[2]], p[v[3]]));
      for (int i : v)
        if (tet_at_point_[i] < 0) tet_at_point_[i] = static_cast<int>(t);
    }
  }

  double value(const Vec3& point) const override {
    const Vec3 q = data_.to_local(point);
    const std::size_t nearest = data_.search->nearest_index(q);
    int t = tet_at_point_[nearest];
    // Visibility walk: step across the face whose opposite coordinate is most
    // negative; it ends on Delaunay meshes, the cap guards against rounding.
    for (std::size_t step = 0; t >= 0 && step < mesh_.tetrahedra.size() + 8; ++step) {
      const std::array<double, 4> l = frames_[t].coordinates(q);
      int worst = 0;
      for (int i = 1; i < 4; ++i)
        if (l[i] < l[worst]) worst = i;
      if (l[worst] >= kInsideTolerance) return blend(t, l);
      const int next = mesh_.neighbours[t][worst];
      if (next < 0) return data_.values[nearest];  // left the convex hull
      t = next;
    }
    return located_by_search(q, nearest);
  }

 private:
  double blend(int t, const std::array<double, 4>& l) const {
    const auto& v = mesh_.tetrahedra[t];
    return l[0] * data_.values[v[0]] + l[1] * data_.values[v[1]] + l[2] * data_.values[v[2]] +
           l[3] * data_.values[v[3]];
  }
  // The walk did not end (rounding on a flat tetrahedron): test them all.
  double located_by_search(const Vec3& q, std::size_t nearest) const {
    for (std::size_t t = 0; t < frames_.size(); ++t) {
      const std::array<double, 4> l = frames_[t].coordinates(q);
      if (l[0] >= kInsideTolerance && l[1] >= kInsideTolerance && l[2] >= kInsideTolerance &&
          l[3] >= kInsideTolerance)
        return blend(static_cast<int>(t), l);
    }
    return data_.values[nearest];
  }

  interpolation::ScatteredData data_;
  Tetrahedralization mesh_;
  std::vector<TetFrame> frames_;
  std::vector<int> tet_at_point_;
};
}  // namespace

std::string DelaunayLinear::description() const {
  return "Linear interpolation in the tetrahedra of the points' Delaunay tetrahedralization (TetGen); exact at "
         "the data, reproduces linear fields inside the convex hull; outside it, the nearest data value.";
}

std::unique_ptr<Interpolant> DelaunayLinear::fit(const std::vector<Vec3>& points, const std::vector<double>& values,
                                                 const ParamValues& params, Progress& progress) const {
  const ParameterReader p(*this, params);  // refuses any parameter: it takes none
  interpolation::ScatteredData data = interpolation::prepare_data(id(), points, values, 4, progress);
  progress.report(0.0, "tetrahedralizing");
  progress.check();
  Tetrahedralization mesh = delaunay_tetrahedralization(data.points(), id());
  return std::make_unique<DelaunayInterpolant>(std::move(data), std::move(mesh), progress);
}

}  // namespace adit::delaunay_linear
