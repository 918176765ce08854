#include "wall_values.h"

#include <adit/error.h>
#include <adit/viz/scalar_source.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>

namespace adit::cutting_plane {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle3 = K::Triangle_3;
using TriangleIterator = std::vector<Triangle3>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

struct WallValues::Index {
  std::vector<Triangle3> triangles;
  std::vector<std::array<double, 3>> values;  // the field at each triangle's corners
  std::vector<double> size;                   // each triangle's longest edge
  std::optional<Tree> tree;
};

WallValues::WallValues(const std::vector<TriangleSurface>& walls, const std::string& field)
    : index_(std::make_unique<Index>()) {
  for (const TriangleSurface& wall : walls) {
    std::optional<viz::ScalarSource> source;
    try {
      source = viz::ScalarSource::resolve(wall.point_fields, field, wall.vertices.size(),
                                          "wall '" + wall.name + "'");
    } catch (const Error&) {
      continue;  // the wall does not carry the field
    }
    for (const Triangle& t : wall.triangles) {
      const Vec3 a = wall.vertices[t[0]], b = wall.vertices[t[1]], c = wall.vertices[t[2]];
      index_->triangles.emplace_back(K::Point_3(a.x, a.y, a.z), K::Point_3(b.x, b.y, b.z),
                                     K::Point_3(c.x, c.y, c.z));
      index_->values.push_back({source->at(t[0]), source->at(t[1]), source->at(t[2])});
      index_->size.push_back(std::max({distance(a, b), distance(b, c), distance(c, a)}));
    }
  }
  if (!index_->triangles.empty())
    index_->tree.emplace(index_->triangles.begin(), index_->triangles.end());
}

WallValues::~WallValues() = default;

std::optional<double> WallValues::at(const Vec3& p) const {
  if (!index_->tree) return std::nullopt;
  const K::Point_3 x(p.x, p.y, p.z);
  const auto [q, primitive] = index_->tree->closest_point_and_primitive(x);
  const std::size_t t = static_cast<std::size_t>(primitive - index_->triangles.begin());
  if (std::sqrt(CGAL::squared_distance(q, x)) > 1e-9 * index_->size[t]) return std::nullopt;
  // Barycentric weights of the closest point.
  const Triangle3& tri = index_->triangles[t];
  const K::Vector_3 e1 = tri[1] - tri[0], e2 = tri[2] - tri[0], n = CGAL::cross_product(e1, e2);
  const double area2 = n.squared_length();
  if (!(area2 > 0)) return index_->values[t][0];
  const double w1 = CGAL::cross_product(q - tri[0], e2) * n / area2;
  const double w2 = CGAL::cross_product(e1, q - tri[0]) * n / area2;
  const std::array<double, 3>& v = index_->values[t];
  return (1 - w1 - w2) * v[0] + w1 * v[1] + w2 * v[2];
}

}  // namespace adit::cutting_plane
