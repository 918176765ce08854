// The cube's corners, edges and faces, and the triangulation of every corner
// classification, generated from first principles (no copied tables):
// on each face the iso-contour segments are found, ambiguous faces are split
// by the decision the caller passes (asymptotic decider), and the segments
// chain into closed loops. A loop is fan-triangulated from a corner whose
// diagonals all cross the cube's interior, or else around its centroid, so
// every mesh edge on a cube face is a face segment shared by exactly the two
// cubes beside it. Because a face's
// segments depend only on that face's four values, neighbouring cubes agree
// on every shared face and the surface is watertight.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace adit::marching_cubes {

// Corner c: bit 0 = +x, bit 1 = +y, bit 2 = +z. Edge e joins two corners.
constexpr std::array<std::array<int, 2>, 12> kEdgeCorners = {{
    {0, 1}, {2, 3}, {4, 5}, {6, 7},   // along x
    {0, 2}, {1, 3}, {4, 6}, {5, 7},   // along y
    {0, 4}, {1, 5}, {2, 6}, {3, 7}}};  // along z

// Faces -x, +x, -y, +y, -z, +z; corners counter-clockwise seen from outside.
constexpr std::array<std::array<int, 4>, 6> kFaceCorners = {{
    {0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}}};

// High corners are those with value >= iso. A face is ambiguous when its
// high corners are diagonal; its decision bit says whether the two high
// corners are joined across the face (true) or the two low ones are.
bool face_is_ambiguous(unsigned high_mask, int face);

// Ids in a triangle: 0-11 a vertex on that edge, kFirstCentroid + q the
// centroid of the loop starting at offset q of centroid_loops().
constexpr int kFirstCentroid = 12;

// Triangles (vertex-id triples) for a classification and the decision bits
// of its ambiguous faces (bit f for face f; other bits ignored). Each
// triangle's right-hand normal points towards higher values.
class CaseTable {
 public:
  CaseTable();
  static unsigned key(unsigned high_mask, unsigned decisions, unsigned ambiguous) {
    return high_mask * 64 + (decisions & ambiguous);
  }
  const std::uint8_t* triangles(unsigned high_mask, unsigned decisions, int& count) const {
    const unsigned k = key(high_mask, decisions, ambiguous_[high_mask]);
    count = static_cast<int>(offset_[k + 1] - offset_[k]) / 3;
    return edges_.data() + offset_[k];
  }
  // Loops triangulated about their centroid, as [n, edge_1 .. edge_n] runs.
  const std::uint8_t* centroid_loops(unsigned high_mask, unsigned decisions, int& length) const {
    const unsigned k = key(high_mask, decisions, ambiguous_[high_mask]);
    length = static_cast<int>(loop_offset_[k + 1] - loop_offset_[k]);
    return loops_.data() + loop_offset_[k];
  }
  // Bit f set when face f is ambiguous for this classification.
  unsigned ambiguous_faces(unsigned high_mask) const { return ambiguous_[high_mask]; }

 private:
  std::array<unsigned, 256> ambiguous_{};
  std::vector<std::uint32_t> offset_;
  std::vector<std::uint8_t> edges_;
  std::vector<std::uint32_t> loop_offset_;
  std::vector<std::uint8_t> loops_;
};

const CaseTable& case_table();

}  // namespace adit::marching_cubes
