#include "cube_topology.h"

#include <array>

namespace adit::marching_cubes {
namespace {

int edge_between(int a, int b) {
  for (int e = 0; e < 12; ++e)
    if ((kEdgeCorners[e][0] == a && kEdgeCorners[e][1] == b) || (kEdgeCorners[e][0] == b && kEdgeCorners[e][1] == a))
      return e;
  return -1;
}

// Directed segments on every face: from where a counter-clockwise walk
// crosses from high to low, to where it crosses back. With the surface
// normal pointing to high values this orientation makes the loops
// counter-clockwise about the normal (right-hand rule).
bool share_a_face(int e1, int e2) {
  for (const auto& face : kFaceCorners) {
    int hits = 0;
    for (int n = 0; n < 4; ++n) {
      const int e = edge_between(face[n], face[(n + 1) % 4]);
      hits += (e == e1) + (e == e2);
    }
    if (hits == 2) return true;
  }
  return false;
}

// A fan apex whose diagonals all cross the cube's interior, so no diagonal
// lies in a face where the neighbouring cube could repeat it; -1 if none.
int interior_fan_apex(const std::vector<int>& loop) {
  const int n = static_cast<int>(loop.size());
  for (int apex = 0; apex < n; ++apex) {
    bool ok = true;
    for (int d = 2; d <= n - 2 && ok; ++d) ok = !share_a_face(loop[apex], loop[(apex + d) % n]);
    if (ok) return apex;
  }
  return -1;
}

struct CaseTriangles {
  std::vector<std::uint8_t> triangles;
  std::vector<std::uint8_t> centroid_loops;
};

CaseTriangles triangulate(unsigned high, unsigned decisions) {
  int next[12];
  for (int& n : next) n = -1;
  for (int f = 0; f < 6; ++f) {
    const auto& c = kFaceCorners[f];
    // Crossings in walk order; on an ambiguous face they alternate down, up.
    std::array<int, 4> edge{};
    std::array<bool, 4> down{};
    int count = 0;
    for (int n = 0; n < 4; ++n) {
      const bool h0 = (high >> c[n]) & 1u, h1 = (high >> c[(n + 1) % 4]) & 1u;
      if (h0 == h1) continue;
      edge[count] = edge_between(c[n], c[(n + 1) % 4]);
      down[count] = h0;
      ++count;
    }
    // join_high: each down-crossing meets the up-crossing after it, cutting
    // off the low corner between them; otherwise the one before it.
    const int step = (count == 4 && !((decisions >> f) & 1u)) ? count - 1 : 1;
    for (int m = 0; m < count; ++m)
      if (down[m]) next[edge[m]] = edge[(m + step) % count];
  }
  CaseTriangles out;
  bool used[12] = {};
  for (int start = 0; start < 12; ++start) {
    if (next[start] < 0 || used[start]) continue;
    std::vector<int> loop;
    for (int e = start; !used[e]; e = next[e]) {
      used[e] = true;
      loop.push_back(e);
    }
    const int n = static_cast<int>(loop.size());
    const int apex = interior_fan_apex(loop);
    if (apex >= 0) {
      for (int m = 1; m + 1 < n; ++m)
        for (int corner : {0, m, m + 1})
          out.triangles.push_back(static_cast<std::uint8_t>(loop[(apex + corner) % n]));
      continue;
    }
    const auto centre = static_cast<std::uint8_t>(kFirstCentroid + out.centroid_loops.size());
    out.centroid_loops.push_back(static_cast<std::uint8_t>(n));
    for (int e : loop) out.centroid_loops.push_back(static_cast<std::uint8_t>(e));
    for (int m = 0; m < n; ++m)
      for (std::uint8_t id : {centre, static_cast<std::uint8_t>(loop[m]), static_cast<std::uint8_t>(loop[(m + 1) % n])})
        out.triangles.push_back(id);
  }
  return out;
}

}  // namespace

bool face_is_ambiguous(unsigned high, int face) {
  const auto& c = kFaceCorners[face];
  const bool h0 = (high >> c[0]) & 1, h1 = (high >> c[1]) & 1, h2 = (high >> c[2]) & 1, h3 = (high >> c[3]) & 1;
  return h0 == h2 && h1 == h3 && h0 != h1;
}

CaseTable::CaseTable() {
  offset_.reserve(256 * 64 + 1);
  offset_.push_back(0);
  loop_offset_.reserve(256 * 64 + 1);
  loop_offset_.push_back(0);
  for (unsigned high = 0; high < 256; ++high) {
    for (int f = 0; f < 6; ++f)
      if (face_is_ambiguous(high, f)) ambiguous_[high] |= 1u << f;
    for (unsigned decisions = 0; decisions < 64; ++decisions) {
      const CaseTriangles t = triangulate(high, decisions);
      edges_.insert(edges_.end(), t.triangles.begin(), t.triangles.end());
      offset_.push_back(static_cast<std::uint32_t>(edges_.size()));
      loops_.insert(loops_.end(), t.centroid_loops.begin(), t.centroid_loops.end());
      loop_offset_.push_back(static_cast<std::uint32_t>(loops_.size()));
    }
  }
}

const CaseTable& case_table() {
  static const CaseTable table;
  return table;
}

}  // namespace adit::marching_cubes
