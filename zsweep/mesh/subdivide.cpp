// 1:8 subdivision: midpoints from EdgeIndex, children from a fixed local table per octahedron
// diagonal whose orientation is settled once on a reference tet at compile time.
#include "zsweep/mesh/subdivide.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "zsweep/core/big_vector.hpp"
#include "zsweep/core/worker_pool.hpp"
#include "zsweep/mesh/edge_index.hpp"

namespace zs {
namespace {

// Local vertex numbering of the split: 0..3 the parent's corners, 4 + e the midpoint of
// kTetEdges[e], i.e. 4:m01 5:m02 6:m03 7:m12 8:m13 9:m23.
using Child = std::array<int, 4>;
using ChildTable = std::array<Child, 8>;

// The octahedron's diagonals join midpoints of opposite edges: (m01,m23), (m02,m13), (m03,m12).
constexpr std::array<std::array<int, 2>, 3> kDiagonals{{{4, 9}, {5, 8}, {6, 7}}};

constexpr Vec3 reference_point(int local) {
  constexpr std::array<Vec3, 4> corner{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  if (local < 4) return corner[local];
  const auto [a, b] = kTetEdges[local - 4];
  return (corner[a] + corner[b]) * 0.5;
}

// Orders a child like its parent: on the positively oriented reference tet the child must be
// positive too, and an affine map carries that relation to every parent.
constexpr Child oriented(Child c) {
  const double v = signed_volume6(reference_point(c[0]), reference_point(c[1]), reference_point(c[2]),
                                  reference_point(c[3]));
  if (v < 0) std::swap(c[2], c[3]);
  return c;
}

constexpr ChildTable child_table(int diagonal) {
  ChildTable t{};
  // Corner tets: the parent shrunk by 1/2 towards each corner.
  t[0] = oriented({0, 4, 5, 6});
  t[1] = oriented({4, 1, 7, 8});
  t[2] = oriented({5, 7, 2, 9});
  t[3] = oriented({6, 8, 9, 3});
  // Around diagonal (p,q) the other four midpoints form the cycle a, b, opp(a), opp(b), because
  // each midpoint is adjacent in the octahedron to every midpoint but its opposite.
  const auto [p, q] = kDiagonals[diagonal];
  const auto& da = kDiagonals[(diagonal + 1) % 3];
  const auto& db = kDiagonals[(diagonal + 2) % 3];
  const std::array<int, 4> ring{da[0], db[0], da[1], db[1]};
  for (int i = 0; i < 4; ++i) t[4 + i] = oriented({p, q, ring[i], ring[(i + 1) % 4]});
  return t;
}

constexpr std::array<ChildTable, 3> kChildren{child_table(0), child_table(1), child_table(2)};

constexpr bool all_children_positive() {
  for (const ChildTable& t : kChildren)
    for (const Child& c : t)
      if (signed_volume6(reference_point(c[0]), reference_point(c[1]), reference_point(c[2]),
                         reference_point(c[3])) <= 0)
        return false;
  return true;
}
static_assert(all_children_positive(), "every child must be a non-degenerate, parent-oriented tet");

double squared_distance(const Vec3& a, const Vec3& b) {
  const Vec3 d = a - b;
  return dot(d, d);
}

// Shortest diagonal keeps the children's shapes closest to the parent's; measuring the stored
// midpoints (not the corners) makes the choice independent of the parent's vertex order.
int pick_diagonal(const std::array<VertexId, 10>& ids, const std::vector<Vec3>& points) {
  int best = 0;
  double best_len = 0;
  VertexId best_id = 0;
  for (int d = 0; d < 3; ++d) {
    const VertexId a = ids[kDiagonals[d][0]], b = ids[kDiagonals[d][1]];
    const double len = squared_distance(points[a], points[b]);
    const VertexId low = std::min(a, b);
    if (d == 0 || len < best_len || (len == best_len && low < best_id)) {
      best = d;
      best_len = len;
      best_id = low;
    }
  }
  return best;
}

}  // namespace

std::array<Tet, 8> split_tet_1to8(const std::array<VertexId, 10>& ids, const std::vector<Vec3>& points) {
  const ChildTable& table = kChildren[pick_diagonal(ids, points)];
  std::array<Tet, 8> out{};
  for (int k = 0; k < 8; ++k) out[k] = {ids[table[k][0]], ids[table[k][1]], ids[table[k][2]], ids[table[k][3]]};
  return out;
}

TetMesh subdivide_1to8(const TetMesh& mesh) {
  const std::size_t nv = mesh.vertex_count();
  const std::size_t nc = mesh.cell_count();
  const EdgeIndex edges = build_edge_index(mesh);
  const std::size_t ne = edges.edge_count();
  constexpr std::size_t kMaxId = std::numeric_limits<std::uint32_t>::max();
  if (nv + ne > kMaxId) throw std::length_error("subdivide_1to8: more than 2^32-1 vertices");
  if (nc * 8 > kMaxId) throw std::length_error("subdivide_1to8: more than 2^32-1 tets");

  TetMesh out;
  resize_on_huge_pages(out.points, nv + ne);
  resize_on_huge_pages(out.scalars, nv + ne);
  std::copy(mesh.points.begin(), mesh.points.end(), out.points.begin());
  std::copy(mesh.scalars.begin(), mesh.scalars.end(), out.scalars.begin());
  parallel_for(0, nv, 4096, [&](const auto& r) {
    for (std::size_t a = r.begin(); a != r.end(); ++a) {
      std::size_t e = edges.higher.offsets[a];
      for (VertexId b : edges.higher.row(a)) {
        out.points[nv + e] = (mesh.points[a] + mesh.points[b]) * 0.5;
        out.scalars[nv + e] = 0.5 * (mesh.scalars[a] + mesh.scalars[b]);
        ++e;
      }
    }
  });

  resize_on_huge_pages(out.tets, nc * 8);
  parallel_for(0, nc, 2048, [&](const auto& r) {
    for (std::size_t c = r.begin(); c != r.end(); ++c) {
      const Tet& t = mesh.tets[c];
      std::array<VertexId, 10> ids{t[0], t[1], t[2], t[3]};
      for (int e = 0; e < 6; ++e)
        ids[4 + e] = static_cast<VertexId>(nv + edges.find(t[kTetEdges[e][0]], t[kTetEdges[e][1]]));
      const std::array<Tet, 8> children = split_tet_1to8(ids, out.points);
      std::copy(children.begin(), children.end(), out.tets.begin() + static_cast<std::ptrdiff_t>(c * 8));
    }
  });
  return out;
}

TetMesh subdivide(const TetMesh& mesh, int levels) {
  if (levels < 0) throw std::invalid_argument("subdivide: negative level count " + std::to_string(levels));
  if (levels == 0) return mesh;
  TetMesh current = subdivide_1to8(mesh);
  for (int i = 1; i < levels; ++i) current = subdivide_1to8(current);
  return current;
}

}  // namespace zs
