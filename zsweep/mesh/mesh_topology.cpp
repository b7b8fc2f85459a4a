#include "zsweep/mesh/mesh_topology.hpp"

#include <algorithm>
#include <cassert>

#include "zsweep/core/worker_pool.hpp"

namespace zs {
namespace {

// A face occurrence in its smallest vertex's bucket: the other two vertices and cell*4+local.
struct FaceUse {
  VertexId mid, hi;
  std::uint32_t cell_local;
  bool same_face(const FaceUse& o) const { return mid == o.mid && hi == o.hi; }
  bool operator<(const FaceUse& o) const {
    if (mid != o.mid) return mid < o.mid;
    if (hi != o.hi) return hi < o.hi;
    return cell_local < o.cell_local;
  }
};

std::array<VertexId, 3> sorted_face(const Tet& t, int opposite) {
  std::array<VertexId, 3> f{};
  int n = 0;
  for (int k = 0; k < 4; ++k)
    if (k != opposite) f[n++] = t[k];
  if (f[0] > f[1]) std::swap(f[0], f[1]);
  if (f[1] > f[2]) std::swap(f[1], f[2]);
  if (f[0] > f[1]) std::swap(f[0], f[1]);
  return f;
}

// The face opposite local vertex k, in an order whose normal points out of a positively
// oriented tet.
constexpr int kOutwardFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

// True when (a, b, c) is an even permutation of (d, e, f) (the same three vertices).
bool same_cyclic_order(const std::array<VertexId, 3>& x, const std::array<VertexId, 3>& y) {
  int shift = 0;
  while (y[shift] != x[0]) ++shift;
  return x[1] == y[(shift + 1) % 3];
}

// Zero-volume cells take their orientation from neighbours with volume, breadth first, so
// two cells sharing a face order it oppositely (consistent orientation).
std::vector<std::int8_t> orient_cells(const TetMesh& mesh, const MeshTopology& topo) {
  const std::size_t nc = mesh.cell_count();
  std::vector<std::int8_t> sign(nc, 0);
  parallel_for(0, nc, 8192, [&](const auto& r) {
    for (std::size_t c = r.begin(); c != r.end(); ++c) {
      const Tet& t = mesh.tets[c];
      const double v = signed_volume6(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
      sign[c] = v > 0 ? 1 : v < 0 ? -1 : 0;
    }
  });
  auto other_cell = [&](CellId c, FaceId f) {
    const auto& fc = topo.face_cells[f];
    return fc[0] == c ? fc[1] : fc[0];
  };
  // Breadth first from the flat cells touching a cell with volume; every queued cell has a
  // neighbour with a sign by the time it is reached.
  std::vector<CellId> queue;
  std::vector<std::uint8_t> queued(nc, 0);
  auto enqueue_flat_neighbours = [&](CellId c) {
    for (FaceId f : topo.cell_faces[c]) {
      const CellId o = other_cell(c, f);
      if (o != kNoCell && sign[o] == 0 && !queued[o]) {
        queued[o] = 1;
        queue.push_back(o);
      }
    }
  };
  for (std::size_t c = 0; c < nc; ++c)
    if (sign[c] == 0)
      for (FaceId f : topo.cell_faces[c])
        if (const CellId o = other_cell(static_cast<CellId>(c), f); o != kNoCell && sign[o] != 0) {
          queued[c] = 1;
          queue.push_back(static_cast<CellId>(c));
          break;
        }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const CellId c = queue[head];
    for (int k = 0; k < 4 && sign[c] == 0; ++k) {
      const FaceId f = topo.cell_faces[c][k];
      const CellId o = other_cell(c, f);
      if (o == kNoCell || sign[o] == 0) continue;
      int ko = 0;
      while (topo.cell_faces[o][ko] != f) ++ko;
      std::array<VertexId, 3> theirs = topo.outward_face(mesh, o, ko);
      if (sign[o] < 0) std::swap(theirs[1], theirs[2]);
      // Consistent: our outward order of the shared face is the reverse of theirs.
      sign[c] = same_cyclic_order(topo.outward_face(mesh, c, k), theirs) ? -1 : 1;
    }
    enqueue_flat_neighbours(c);
  }
  for (auto& s : sign)
    if (s == 0) s = 1;
  return sign;
}

std::vector<std::uint64_t> exclusive_prefix(const std::vector<std::uint64_t>& counts) {
  std::vector<std::uint64_t> off(counts.size() + 1, 0);
  for (std::size_t i = 0; i < counts.size(); ++i) off[i + 1] = off[i] + counts[i];
  return off;
}

// Inverts a list of (row → item) pairs into a CSR whose rows are sorted ascending, because
// items are visited in ascending order.
template <class ForEachPair>
Csr invert(std::size_t rows, ForEachPair&& for_each_pair) {
  Csr csr;
  std::vector<std::uint64_t> count(rows, 0);
  for_each_pair([&](std::uint32_t row, std::uint32_t) { ++count[row]; });
  csr.offsets = exclusive_prefix(count);
  csr.items.resize(csr.offsets.back());
  std::vector<std::uint64_t> cursor(csr.offsets.begin(), csr.offsets.end() - 1);
  for_each_pair([&](std::uint32_t row, std::uint32_t item) { csr.items[cursor[row]++] = item; });
  return csr;
}

}  // namespace

std::array<VertexId, 3> MeshTopology::outward_face(const TetMesh& mesh, CellId c, int k) const {
  const Tet& t = mesh.tets[c];
  const auto& o = kOutwardFace[k];
  return {t[o[0]], t[o[1]], t[o[2]]};
}

std::size_t MeshTopology::bytes() const {
  return faces.size() * sizeof(faces[0]) + face_cells.size() * sizeof(face_cells[0]) +
         cell_faces.size() * sizeof(cell_faces[0]) + vertex_cells.bytes() +
         cell_orientation.size();
}

MeshTopology build_topology(const TetMesh& mesh) {
  const std::size_t nv = mesh.vertex_count();
  const std::size_t nc = mesh.cell_count();
  MeshTopology topo;

  // 1. Bucket the 4·nc face occurrences by their smallest vertex (counting sort).
  std::vector<std::uint64_t> count(nv, 0);
  for (const Tet& t : mesh.tets)
    for (int k = 0; k < 4; ++k) ++count[sorted_face(t, k)[0]];
  const std::vector<std::uint64_t> bucket = exclusive_prefix(count);
  std::vector<FaceUse> uses(bucket.back());
  {
    std::vector<std::uint64_t> cursor(bucket.begin(), bucket.end() - 1);
    for (std::size_t c = 0; c < nc; ++c)
      for (int k = 0; k < 4; ++k) {
        const auto f = sorted_face(mesh.tets[c], k);
        uses[cursor[f[0]]++] = {f[1], f[2], static_cast<std::uint32_t>(c * 4 + k)};
      }
  }

  // 2. Sort each bucket and count its distinct faces, in parallel.
  std::vector<std::uint64_t> unique(nv, 0);
  parallel_for(0, nv, 4096, [&](const auto& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      auto* b = uses.data() + bucket[v];
      auto* e = uses.data() + bucket[v + 1];
      std::sort(b, e);
      std::uint64_t u = 0;
      for (auto* p = b; p != e; ++p)
        if (p == b || !p->same_face(p[-1])) ++u;
      unique[v] = u;
    }
  });
  const std::vector<std::uint64_t> first_face = exclusive_prefix(unique);
  const std::size_t nf = first_face.back();

  // 3. Number the faces in bucket order and record their cells.
  topo.faces.resize(nf);
  topo.face_cells.assign(nf, {kNoCell, kNoCell});
  topo.cell_faces.resize(nc);
  std::vector<std::uint32_t> sharing(nf, 0);
  parallel_for(0, nv, 4096, [&](const auto& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      std::uint64_t f = first_face[v] - 1;
      for (std::uint64_t i = bucket[v]; i < bucket[v + 1]; ++i) {
        const FaceUse& u = uses[i];
        if (i == bucket[v] || !u.same_face(uses[i - 1])) {
          ++f;
          topo.faces[f] = {static_cast<VertexId>(v), u.mid, u.hi};
        }
        const CellId cell = u.cell_local / 4;
        if (sharing[f] < 2) topo.face_cells[f][sharing[f]] = cell;
        ++sharing[f];
        topo.cell_faces[cell][u.cell_local % 4] = static_cast<FaceId>(f);
      }
    }
  });
  for (std::size_t f = 0; f < nf; ++f) {
    if (sharing[f] == 1) ++topo.boundary_faces;
    if (sharing[f] > 2) ++topo.nonmanifold_faces;
  }

  // 4. Use sets.
  topo.vertex_cells = invert(nv, [&](auto&& emit) {
    for (std::size_t c = 0; c < nc; ++c)
      for (VertexId v : mesh.tets[c]) emit(v, static_cast<std::uint32_t>(c));
  });
  topo.cell_orientation = orient_cells(mesh, topo);
  return topo;
}

}  // namespace zs
