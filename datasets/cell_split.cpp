// Splitting hexahedra, voxels, wedges and pyramids (VTK corner order) into tetrahedra so that
// neighbouring cells agree on how their shared quad faces are cut: the mesh stays conforming.
#include "datasets/cell_split.hpp"

#include <array>

namespace zs {
namespace {

// Faces listed counter-clockwise seen from outside, so that the tet (m, a, b, c) over an
// outward face (a, b, c) has positive volume whenever m lies on the inner side.
struct Shape {
  int face_count;
  std::array<std::array<int, 4>, 6> faces;  // -1 in slot 3 marks a triangle
};

constexpr Shape kHex{6, {{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}}};
constexpr Shape kWedge{5, {{{0, 1, 2, -1}, {3, 5, 4, -1}, {0, 3, 4, 1}, {1, 4, 5, 2}, {2, 5, 3, 0}, {}}}};
constexpr Shape kPyramid{5, {{{0, 3, 2, 1}, {0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}, {}}}};
// The hexahedron corner diagonally opposite each corner.
constexpr std::array<int, 8> kHexOpposite{6, 7, 4, 5, 2, 3, 0, 1};

struct Emitter {
  std::vector<Tet>& out;
  std::size_t added = 0;
  void operator()(VertexId a, VertexId b, VertexId c, VertexId d) {
    // A repeated id only arises in a collapsed cell; that tet would be flat.
    if (a == b || a == c || a == d || b == c || b == d || c == d) return;
    out.push_back({a, b, c, d});
    ++added;
  }
};

template <std::size_t N>
int smallest_corner(std::span<const VertexId, N> ids) {
  int m = 0;
  for (int i = 1; i < static_cast<int>(N); ++i)
    if (ids[i] < ids[m]) m = i;
  return m;
}

bool face_has(const std::array<int, 4>& f, int corner) {
  return f[0] == corner || f[1] == corner || f[2] == corner || f[3] == corner;
}

// The quad rotated to start at its smallest-id corner: its cut is then q[0]-q[2].
template <std::size_t N>
std::array<int, 4> rotate_to_smallest(std::span<const VertexId, N> ids, const std::array<int, 4>& f) {
  int s = 0;
  for (int k = 1; k < 4; ++k)
    if (ids[f[k]] < ids[f[s]]) s = k;
  return {f[s], f[(s + 1) % 4], f[(s + 2) % 4], f[(s + 3) % 4]};
}

template <std::size_t N>
std::size_t cone_split(std::span<const VertexId, N> ids, const Shape& shape, int m, std::vector<Tet>& out) {
  Emitter emit{out};
  for (int f = 0; f < shape.face_count; ++f) {
    const auto& face = shape.faces[f];
    if (face_has(face, m)) continue;
    if (face[3] < 0) {
      emit(ids[m], ids[face[0]], ids[face[1]], ids[face[2]]);
      continue;
    }
    const auto q = rotate_to_smallest(ids, face);
    emit(ids[m], ids[q[0]], ids[q[1]], ids[q[2]]);
    emit(ids[m], ids[q[0]], ids[q[2]], ids[q[3]]);
  }
  return emit.added;
}

// The 5-tet hexahedron, when none of the three faces around the opposite corner o is cut
// through o. Those faces' cuts then join o's three neighbours pairwise, bounding the corner
// tet at o and the central tet; the other half of each far face gives a tet at a corner next
// to m, coned from m as usual.
std::size_t five_tet_split(std::span<const VertexId, 8> ids, int m, int o, std::vector<Tet>& out) {
  Emitter emit{out};
  std::array<int, 8> next{};  // next[a] = b for each far-face triangle (a, o, b) in outward order
  int first = -1;
  for (int f = 0; f < kHex.face_count; ++f) {
    const auto& face = kHex.faces[f];
    if (!face_has(face, o)) continue;
    const auto q = rotate_to_smallest(ids, face);
    // The cut q0-q2 avoids o, so o is q1 or q3; the other triangle is coned from m.
    if (q[1] == o) {
      emit(ids[m], ids[q[0]], ids[q[2]], ids[q[3]]);
      next[q[0]] = q[2];
      first = q[0];
    } else {
      emit(ids[m], ids[q[0]], ids[q[1]], ids[q[2]]);
      next[q[2]] = q[0];
      first = q[2];
    }
  }
  // The three (m, a, o, b) tets they replace are positive with a→b running c0→c1→c2, which
  // fixes the orientation of the two tets that fill the same space.
  const int c0 = first, c1 = next[c0], c2 = next[c1];
  emit(ids[m], ids[c0], ids[c2], ids[c1]);
  emit(ids[o], ids[c0], ids[c1], ids[c2]);
  return emit.added;
}

}  // namespace

std::size_t split_hexahedron(std::span<const VertexId, 8> ids, std::vector<Tet>& out) {
  const int m = smallest_corner(ids);
  const int o = kHexOpposite[m];
  bool cut_avoids_o = true;
  for (int f = 0; f < kHex.face_count && cut_avoids_o; ++f) {
    const auto& face = kHex.faces[f];
    if (!face_has(face, o)) continue;
    const auto q = rotate_to_smallest(ids, face);
    cut_avoids_o = q[0] != o && q[2] != o;
  }
  return cut_avoids_o ? five_tet_split(ids, m, o, out) : cone_split(ids, kHex, m, out);
}

std::size_t split_voxel(std::span<const VertexId, 8> ids, std::vector<Tet>& out) {
  const std::array<VertexId, 8> hex{ids[0], ids[1], ids[3], ids[2], ids[4], ids[5], ids[7], ids[6]};
  return split_hexahedron(std::span<const VertexId, 8>(hex), out);
}

std::size_t split_wedge(std::span<const VertexId, 6> ids, std::vector<Tet>& out) {
  return cone_split(ids, kWedge, smallest_corner(ids), out);
}

std::size_t split_pyramid(std::span<const VertexId, 5> ids, std::vector<Tet>& out) {
  return cone_split(ids, kPyramid, smallest_corner(ids), out);
}

}  // namespace zs
