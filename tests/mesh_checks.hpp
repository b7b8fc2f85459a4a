// Shared helpers of the mesh tests: loading SPX, signed volumes, byte equality, brute-force
// reference structures and the topology invariants every mesh must satisfy.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>
#include <set>
#include <vector>

#include "datasets/off_format.hpp"
#include "test_support.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/mesh/tet_mesh.hpp"

namespace zs::test {

// SPX from the shared datasets; an empty mesh only when ZS_ALLOW_MISSING_DATA=1 let it be absent.
inline TetMesh load_spx() {
  const std::string path = shared_data("spx.off");
  if (path.empty()) return {};
  return read_off(path);
}

inline double volume6(const TetMesh& m, std::size_t c) {
  const Tet& t = m.tets[c];
  return signed_volume6(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
}

// Neumaier's compensated summation: the error no longer grows with the number of terms.
class CompensatedSum {
 public:
  void add(double x) {
    const double t = sum_ + x;
    compensation_ += std::fabs(sum_) >= std::fabs(x) ? (sum_ - t) + x : (x - t) + sum_;
    sum_ = t;
  }
  double value() const { return sum_ + compensation_; }

 private:
  double sum_ = 0, compensation_ = 0;
};

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
inline bool same_bytes(const TetMesh& a, const TetMesh& b) {
  return same_bytes(a.points, b.points) && same_bytes(a.scalars, b.scalars) && same_bytes(a.tets, b.tets);
}

inline std::array<VertexId, 3> face_without(const Tet& t, int k) {
  std::array<VertexId, 3> f{};
  int n = 0;
  for (int q = 0; q < 4; ++q)
    if (q != k) f[n++] = t[q];
  std::sort(f.begin(), f.end());
  return f;
}

// Cells connected through shared faces (union-find over face_cells).
inline std::size_t face_connected_components(const TetMesh& mesh, const MeshTopology& topo) {
  std::vector<std::size_t> parent(mesh.cell_count());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](std::size_t c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  };
  for (const auto& fc : topo.face_cells)
    if (fc[1] != kNoCell) parent[root(fc[0])] = root(fc[1]);
  std::size_t roots = 0;
  for (std::size_t c = 0; c < parent.size(); ++c) roots += root(c) == c;
  return roots;
}

// The invariants any conforming, manifold mesh's topology must satisfy. `brute_force` adds the
// quadratic-time checks of the use sets, for small meshes.
inline void check_topology_invariants(const TetMesh& mesh, const MeshTopology& topo, bool brute_force) {
  const std::size_t nf = topo.face_count();
  REQUIRE(topo.face_cells.size() == nf);
  REQUIRE(topo.cell_faces.size() == mesh.cell_count());
  CHECK(topo.nonmanifold_faces == 0);

  std::size_t boundary = 0;
  bool faces_sorted = true, cells_hold_faces = true, cells_ascending = true;
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& v = topo.faces[f];
    faces_sorted &= v[0] < v[1] && v[1] < v[2] && (f == 0 || topo.faces[f - 1] < v);
    boundary += topo.is_boundary(static_cast<FaceId>(f));
    // Ascending cell ids (a boundary face's kNoCell last): fixed by the mesh, not by the threads.
    cells_ascending &= topo.face_cells[f][0] < topo.face_cells[f][1];
    for (CellId c : topo.face_cells[f]) {
      if (c == kNoCell) continue;
      const Tet& t = mesh.tets[c];
      for (VertexId x : v) cells_hold_faces &= std::find(t.begin(), t.end(), x) != t.end();
    }
  }
  CHECK(faces_sorted);
  CHECK(cells_hold_faces);
  CHECK(cells_ascending);
  CHECK(boundary == topo.boundary_faces);
  CHECK(4 * mesh.cell_count() == 2 * (nf - boundary) + boundary);

  bool cell_faces_match = true;
  for (std::size_t c = 0; c < mesh.cell_count(); ++c)
    for (int k = 0; k < 4; ++k) {
      const FaceId f = topo.cell_faces[c][k];
      cell_faces_match &= f < nf && topo.faces[f] == face_without(mesh.tets[c], k) &&
                          (topo.face_cells[f][0] == c || topo.face_cells[f][1] == c);
    }
  CHECK(cell_faces_match);

  REQUIRE(topo.vertex_cells.rows() == mesh.vertex_count());
  if (!brute_force) return;
  bool vc_ok = true;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    std::vector<std::uint32_t> cells;
    for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
      const Tet& t = mesh.tets[c];
      if (std::find(t.begin(), t.end(), v) != t.end()) cells.push_back(static_cast<std::uint32_t>(c));
    }
    const auto rc = topo.vertex_cells.row(v);
    vc_ok &= std::vector<std::uint32_t>(rc.begin(), rc.end()) == cells;
  }
  CHECK(vc_ok);
}

}  // namespace zs::test
