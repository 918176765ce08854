#include "core/conformance/dataset_checks.h"

#include <cmath>
#include <cstring>

namespace adit::core::conformance {
namespace {

bool finite(Vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::string field_sizes(const FieldSet& set, std::size_t items, const std::string& owner) {
  for (const Field& f : set.fields)
    if (f.values.size() != items * f.components())
      return owner + ": field '" + f.name + "' has " + std::to_string(f.values.size()) + " values for " +
             std::to_string(items) + " items of " + std::to_string(f.components()) + " components";
  return {};
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

bool same_points(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0);
}

std::string field_difference(const FieldSet& a, const FieldSet& b, const std::string& owner) {
  if (a.fields.size() != b.fields.size()) return owner + ": another number of fields";
  for (std::size_t f = 0; f < a.fields.size(); ++f)
    if (a.fields[f].name != b.fields[f].name || !same_bits(a.fields[f].values, b.fields[f].values))
      return owner + ": field '" + a.fields[f].name + "' differs";
  return {};
}

}  // namespace

std::string find_problem(const ImportedDataset& data) {
  for (const Grid3D& g : data.grids) {
    const std::string owner = "grid '" + g.name + "'";
    for (int a = 0; a < 3; ++a)
      if (g.dims[a] < 1) return owner + ": " + std::to_string(g.dims[a]) + " points along an axis";
    const double spacing[3] = {g.spacing.x, g.spacing.y, g.spacing.z};
    for (int a = 0; a < 3; ++a)
      if (g.dims[a] > 1 && !(std::isfinite(spacing[a]) && spacing[a] > 0))
        return owner + ": spacing " + std::to_string(spacing[a]) + " along an axis of " + std::to_string(g.dims[a]) +
               " points";
    if (!finite(g.origin)) return owner + ": origin not finite";
    if (!g.mask.empty() && g.mask.size() != g.point_count()) return owner + ": mask size differs from the points";
    if (std::string p = field_sizes(g.fields, g.point_count(), owner); !p.empty()) return p;
  }
  for (const LabelledPoints& s : data.labelled_points) {
    const std::string owner = "labelled points '" + s.name + "'";
    if (s.labels.size() != s.positions.size())
      return owner + ": " + std::to_string(s.labels.size()) + " labels for " + std::to_string(s.positions.size()) +
             " points";
    for (std::size_t i = 0; i < s.positions.size(); ++i)
      if (!finite(s.positions[i])) return owner + ": point " + std::to_string(i) + " not finite";
    if (std::string p = field_sizes(s.attributes, s.positions.size(), owner); !p.empty()) return p;
  }
  for (const SegmentSet& s : data.segment_sets) {
    const std::string owner = "segments '" + s.name + "'";
    if (s.starts.size() != s.ends.size())
      return owner + ": " + std::to_string(s.starts.size()) + " starts for " + std::to_string(s.ends.size()) + " ends";
    for (std::size_t i = 0; i < s.starts.size(); ++i)
      if (!finite(s.starts[i]) || !finite(s.ends[i])) return owner + ": segment " + std::to_string(i) + " not finite";
    if (std::string p = field_sizes(s.attributes, s.starts.size(), owner); !p.empty()) return p;
  }
  return {};
}

std::size_t entity_count(const ImportedDataset& data) {
  return data.grids.size() + data.labelled_points.size() + data.segment_sets.size();
}

std::string find_difference(const ImportedDataset& a, const ImportedDataset& b) {
  if (a.grids.size() != b.grids.size() || a.labelled_points.size() != b.labelled_points.size() ||
      a.segment_sets.size() != b.segment_sets.size())
    return "another number of grids, labelled point sets or segment sets";
  for (std::size_t i = 0; i < a.grids.size(); ++i) {
    const Grid3D &x = a.grids[i], &y = b.grids[i];
    if (x.dims != y.dims || !(x.origin == y.origin) || !(x.spacing == y.spacing) || x.mask != y.mask)
      return "grid '" + x.name + "': another lattice";
    if (std::string d = field_difference(x.fields, y.fields, "grid '" + x.name + "'"); !d.empty()) return d;
  }
  for (std::size_t i = 0; i < a.labelled_points.size(); ++i) {
    const LabelledPoints &x = a.labelled_points[i], &y = b.labelled_points[i];
    if (x.labels != y.labels || !same_points(x.positions, y.positions))
      return "labelled points '" + x.name + "': other points";
    if (std::string d = field_difference(x.attributes, y.attributes, "labelled points '" + x.name + "'"); !d.empty())
      return d;
  }
  for (std::size_t i = 0; i < a.segment_sets.size(); ++i) {
    const SegmentSet &x = a.segment_sets[i], &y = b.segment_sets[i];
    if (!same_points(x.starts, y.starts) || !same_points(x.ends, y.ends)) return "segments '" + x.name + "': other ends";
    if (std::string d = field_difference(x.attributes, y.attributes, "segments '" + x.name + "'"); !d.empty()) return d;
  }
  return {};
}

}  // namespace adit::core::conformance
