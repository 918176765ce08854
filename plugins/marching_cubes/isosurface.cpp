#include "isosurface.h"

#include "cube_topology.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace adit::marching_cubes {
namespace {

constexpr std::uint32_t kNoVertex = std::numeric_limits<std::uint32_t>::max();
constexpr int kMaxCentroidRuns = 64;  // loop runs of one cube: at most 4 loops of up to 12 edges

class Extractor {
 public:
  Extractor(const ScalarVolume& volume, double iso)
      : vol_(volume), iso_(iso), nx_(volume.dims[0]), ny_(volume.dims[1]), nz_(volume.dims[2]),
        nxy_(static_cast<std::size_t>(nx_) * ny_) {
    // A smooth surface crosses about one voxel column in ten: a first guess.
    const std::size_t guess = 2 * nxy_;
    mesh_.positions.reserve(guess);
    mesh_.normals.reserve(guess);
    mesh_.indices.reserve(6 * guess);
    for (auto& layer : x_edges_) layer.assign(nxy_, kNoVertex);
    for (auto& layer : y_edges_) layer.assign(nxy_, kNoVertex);
    z_edges_.assign(nxy_, kNoVertex);
  }

  RenderMesh run(Progress& progress) {
    const CaseTable& table = case_table();
    const std::size_t corner_offset[8] = {0, 1, std::size_t(nx_), std::size_t(nx_) + 1,
                                          nxy_, nxy_ + 1, nxy_ + nx_, nxy_ + nx_ + 1};
    for (int k = 0; k + 1 < nz_; ++k) {
      if (k % 8 == 0) {
        progress.check();
        progress.report(static_cast<double>(k) / (nz_ - 1), "isosurface");
      }
      lower_ = k & 1;
      if (k > 0) {
        x_edges_[lower_ ^ 1].assign(nxy_, kNoVertex);
        y_edges_[lower_ ^ 1].assign(nxy_, kNoVertex);
        z_edges_.assign(nxy_, kNoVertex);
      }
      k_ = k;
      for (int j = 0; j + 1 < ny_; ++j) {
        for (int i = 0; i + 1 < nx_; ++i) {
          const std::size_t base = i + nx_ * (j + static_cast<std::size_t>(ny_) * k);
          double v[8];
          unsigned high = 0;
          bool valid = true;
          for (int c = 0; c < 8; ++c) {
            v[c] = vol_.values[base + corner_offset[c]];
            valid &= (v[c] == v[c]);
            high |= (v[c] >= iso_ ? 1u : 0u) << c;
          }
          if (high == 0 || high == 255 || !valid) continue;
          if (vol_.mask) {
            int masked = 0;
            for (int c = 0; c < 8; ++c) masked += vol_.mask[base + corner_offset[c]] != 0;
            if (masked == 8) continue;
          }
          unsigned decisions = 0;
          if (unsigned faces = table.ambiguous_faces(high)) {
            for (int f = 0; f < 6; ++f) {
              if (!((faces >> f) & 1)) continue;
              const auto& fc = kFaceCorners[f];
              // Asymptotic decider: the bilinear saddle is above iso exactly
              // when the product of the high diagonal (shifted by iso)
              // exceeds that of the low one. Products only, so both voxels
              // sharing the face decide identically.
              const double p02 = (v[fc[0]] - iso_) * (v[fc[2]] - iso_);
              const double p13 = (v[fc[1]] - iso_) * (v[fc[3]] - iso_);
              const bool first_high = (high >> fc[0]) & 1;
              if (first_high ? p02 > p13 : p13 > p02) decisions |= 1u << f;
            }
          }
          int count = 0, loops_length = 0;
          const std::uint8_t* tri = table.triangles(high, decisions, count);
          const std::uint8_t* loops = table.centroid_loops(high, decisions, loops_length);
          std::uint32_t centroid[kMaxCentroidRuns];
          for (int at = 0; at < loops_length; at += loops[at] + 1) centroid[at] = add_centroid(i, j, loops + at, v);
          for (int t = 0; t < 3 * count; ++t)
            mesh_.indices.push_back(tri[t] < kFirstCentroid ? vertex_on_edge(i, j, tri[t], v)
                                                             : centroid[tri[t] - kFirstCentroid]);
        }
      }
    }
    repair_zero_normals();
    return std::move(mesh_);
  }

 private:
  std::uint32_t& slot(int i, int j, int edge) {
    const std::size_t at = i + static_cast<std::size_t>(nx_) * j;
    switch (edge) {
      case 0: return x_edges_[lower_][at];
      case 1: return x_edges_[lower_][at + nx_];
      case 2: return x_edges_[lower_ ^ 1][at];
      case 3: return x_edges_[lower_ ^ 1][at + nx_];
      case 4: return y_edges_[lower_][at];
      case 5: return y_edges_[lower_][at + 1];
      case 6: return y_edges_[lower_ ^ 1][at];
      case 7: return y_edges_[lower_ ^ 1][at + 1];
      case 8: return z_edges_[at];
      case 9: return z_edges_[at + 1];
      case 10: return z_edges_[at + nx_];
      default: return z_edges_[at + nx_ + 1];
    }
  }

  std::uint32_t vertex_on_edge(int i, int j, int edge, const double (&v)[8]) {
    std::uint32_t& id = slot(i, j, edge);
    if (id != kNoVertex) return id;
    const int a = kEdgeCorners[edge][0], b = kEdgeCorners[edge][1];
    const double t = (iso_ - v[a]) / (v[b] - v[a]);
    const int ia = i + (a & 1), ja = j + ((a >> 1) & 1), ka = k_ + ((a >> 2) & 1);
    const int ib = i + (b & 1), jb = j + ((b >> 1) & 1), kb = k_ + ((b >> 2) & 1);
    const Vec3 pa = point(ia, ja, ka), pb = point(ib, jb, kb);
    const Vec3 ga = gradient(ia, ja, ka), gb = gradient(ib, jb, kb);
    id = static_cast<std::uint32_t>(mesh_.positions.size());
    mesh_.positions.push_back(pa + t * (pb - pa));
    mesh_.normals.push_back(unit(ga + t * (gb - ga)));
    return id;
  }

  // A vertex at the mean of the loop's edge vertices (loop = [n, edges...]).
  std::uint32_t add_centroid(int i, int j, const std::uint8_t* loop, const double (&v)[8]) {
    Vec3 p{0, 0, 0}, n{0, 0, 0};
    for (int m = 1; m <= loop[0]; ++m) {
      const std::uint32_t id = vertex_on_edge(i, j, loop[m], v);
      p = p + mesh_.positions[id];
      n = n + mesh_.normals[id];
    }
    mesh_.positions.push_back((1.0 / loop[0]) * p);
    mesh_.normals.push_back(unit(n));
    return static_cast<std::uint32_t>(mesh_.positions.size() - 1);
  }

  Vec3 point(int i, int j, int k) const {
    return {vol_.origin.x + i * vol_.spacing.x, vol_.origin.y + j * vol_.spacing.y, vol_.origin.z + k * vol_.spacing.z};
  }

  double value(int i, int j, int k) const { return vol_.values[i + nx_ * (j + static_cast<std::size_t>(ny_) * k)]; }

  // Central differences, one-sided where a neighbour is missing.
  Vec3 gradient(int i, int j, int k) const {
    const double c = value(i, j, k);
    auto axis = [&](int di, int dj, int dk, int n, int along, double h) {
      const double lo = along > 0 ? value(i - di, j - dj, k - dk) : std::nan("");
      const double hi = along + 1 < n ? value(i + di, j + dj, k + dk) : std::nan("");
      const bool has_lo = lo == lo, has_hi = hi == hi;
      if (has_lo && has_hi) return (hi - lo) / (2 * h);
      if (has_hi) return (hi - c) / h;
      if (has_lo) return (c - lo) / h;
      return 0.0;
    };
    return {axis(1, 0, 0, nx_, i, vol_.spacing.x), axis(0, 1, 0, ny_, j, vol_.spacing.y),
            axis(0, 0, 1, nz_, k, vol_.spacing.z)};
  }

  static Vec3 unit(Vec3 v) {
    const double length = std::sqrt(dot(v, v));
    return length > 0 ? (1.0 / length) * v : Vec3{0, 0, 0};
  }

  // Flat gradients (a plateau touching iso) leave a zero normal: use the
  // mean of the adjacent triangles' normals there.
  void repair_zero_normals() {
    std::vector<Vec3> sum(mesh_.positions.size());
    bool any = false;
    for (const Vec3& n : mesh_.normals) any |= dot(n, n) == 0;
    if (!any) return;
    for (std::size_t t = 0; t + 2 < mesh_.indices.size(); t += 3) {
      const auto a = mesh_.indices[t], b = mesh_.indices[t + 1], c = mesh_.indices[t + 2];
      const Vec3 n = cross(mesh_.positions[b] - mesh_.positions[a], mesh_.positions[c] - mesh_.positions[a]);
      for (auto id : {a, b, c}) sum[id] = sum[id] + n;
    }
    for (std::size_t v = 0; v < mesh_.normals.size(); ++v)
      if (dot(mesh_.normals[v], mesh_.normals[v]) == 0) mesh_.normals[v] = unit(sum[v]);
  }

  const ScalarVolume& vol_;
  const double iso_;
  const int nx_, ny_, nz_;
  const std::size_t nxy_;
  int lower_ = 0, k_ = 0;
  std::vector<std::uint32_t> x_edges_[2], y_edges_[2], z_edges_;
  RenderMesh mesh_;
};

}  // namespace

RenderMesh extract_isosurface(const ScalarVolume& volume, double iso, Progress& progress) {
  for (int d : volume.dims)
    if (d < 2) return {};
  if (!volume.values || !std::isfinite(iso)) return {};
  return Extractor(volume, iso).run(progress);
}

}  // namespace adit::marching_cubes
