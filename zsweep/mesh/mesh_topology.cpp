#include "zsweep/mesh/mesh_topology.hpp"

#include <algorithm>
#include <atomic>

#include "zsweep/core/big_vector.hpp"
#include "zsweep/core/worker_pool.hpp"

namespace zs {
namespace {

// A face occurrence in its smallest vertex's bucket: the other two vertices and cell*4+local.
struct FaceUse {
  VertexId mid, hi;
  std::uint32_t cell_local;
  // (mid, hi) as one integer: one comparison decides nearly every pair of a bucket's sort.
  std::uint64_t face() const { return std::uint64_t(mid) << 32 | hi; }
  bool same_face(const FaceUse& o) const { return face() == o.face(); }
  bool operator<(const FaceUse& o) const {
    const std::uint64_t a = face(), b = o.face();
    return a != b ? a < b : cell_local < o.cell_local;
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

// The uses of cell c's faces whose smallest vertex is v (v a vertex of c). Only the cell's
// smallest vertex is the smallest of any face containing it (three faces); its second smallest
// is that of one face, the one opposite the smallest; the other two vertices head no face.
void gather_bucket_uses(const Tet& t, CellId c, VertexId v, std::vector<FaceUse>& out) {
  int lowest = 0;
  for (int k = 1; k < 4; ++k)
    if (t[k] < t[lowest]) lowest = k;
  if (t[lowest] == v) {
    for (int k = 0; k < 4; ++k)
      if (k != lowest) {
        const auto f = sorted_face(t, k);
        out.push_back({f[1], f[2], c * 4 + static_cast<std::uint32_t>(k)});
      }
    return;
  }
  const auto f = sorted_face(t, lowest);
  if (f[0] == v) out.push_back({f[1], f[2], c * 4 + static_cast<std::uint32_t>(lowest)});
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
  std::vector<std::int8_t> sign;
  resize_on_huge_pages(sign, nc);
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
  std::vector<std::uint8_t> queued;
  resize_on_huge_pages(queued, nc);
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
  std::vector<std::uint64_t> off;
  resize_on_huge_pages(off, counts.size() + 1);
  for (std::size_t i = 0; i < counts.size(); ++i) off[i + 1] = off[i] + counts[i];
  return off;
}

// One more in slot `at`, returning the count before it: the parallel counting sorts below count
// and place with relaxed atomic increments; where an item lands inside its row is then up to
// the threads, and each row is sorted afterwards.
std::uint64_t bump(std::uint64_t& at) { return std::atomic_ref<std::uint64_t>(at).fetch_add(1, std::memory_order_relaxed); }

// The vertex → cell use sets, each row sorted ascending.
UseSets cell_use_sets(const TetMesh& mesh) {
  const std::size_t nv = mesh.vertex_count(), nc = mesh.cell_count();
  UseSets csr;
  std::vector<std::uint64_t> count;
  resize_on_huge_pages(count, nv);
  parallel_for(0, nc, 16384, [&](const auto& r) {
    for (std::size_t c = r.begin(); c != r.end(); ++c)
      for (VertexId v : mesh.tets[c]) bump(count[v]);
  });
  csr.offsets = exclusive_prefix(count);
  csr.items.resize(csr.offsets.back());
  std::copy(csr.offsets.begin(), csr.offsets.end() - 1, count.begin());  // now each row's cursor
  parallel_for(0, nc, 16384, [&](const auto& r) {
    for (std::size_t c = r.begin(); c != r.end(); ++c)
      for (VertexId v : mesh.tets[c]) csr.items[bump(count[v])] = static_cast<std::uint32_t>(c);
  });
  parallel_for(0, nv, 4096, [&](const auto& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v)
      std::sort(csr.items.begin() + csr.offsets[v], csr.items.begin() + csr.offsets[v + 1]);
  });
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

  // 1. Use sets first: a face belongs to the bucket of its smallest vertex, and only that
  // vertex's cells can hold it, so each bucket is gathered from one row into a small buffer
  // instead of a 4·nc array of face uses written out and read back.
  topo.vertex_cells = cell_use_sets(mesh);

  // 2. Buckets in chunks of consecutive vertices. Faces are numbered in vertex order, so a chunk
  // can write its faces once the chunks before it have counted theirs: it gathers and sorts its
  // buckets once, waits for where its predecessor's faces end, publishes where its own end, and
  // writes. Chunks are claimed in order, so the one waited for is running or done.
  constexpr std::size_t kChunk = 1024;  // vertices: a chunk's uses stay in cache until written
  const std::size_t chunks = (nv + kChunk - 1) / kChunk;
  // faces_before[i]: the faces of chunks before i, once chunk i - 1 has counted them. A chunk
  // that throws publishes kFailed instead, and every later chunk passes it on without writing,
  // so no worker waits for a count that never comes; the pool rethrows the first exception.
  constexpr std::uint64_t kUncounted = ~std::uint64_t(0), kFailed = kUncounted - 1;
  std::vector<std::atomic<std::uint64_t>> faces_before(chunks + 1);
  faces_before[0].store(0);
  for (std::size_t i = 1; i <= chunks; ++i) faces_before[i].store(kUncounted);
  auto publish = [&](std::size_t i, std::uint64_t value) {
    faces_before[i].store(value, std::memory_order_release);
    faces_before[i].notify_all();
  };

  // Sized as if no face were shared (each has one use at least); pages never written are never
  // touched, and the size drops to the count once every chunk has published (the capacity stays:
  // address space, not memory).
  topo.faces.resize(4 * nc);
  topo.face_cells.resize(4 * nc);
  topo.cell_faces.resize(nc);
  std::atomic<std::size_t> next_chunk{0}, boundary{0}, nonmanifold{0};
  const int workers = static_cast<int>(std::min<std::size_t>(chunks, std::max(1, current_concurrency())));
  WorkerPool::shared().run(workers, [&](int) {
    std::vector<FaceUse> uses;
    std::vector<std::uint32_t> bucket_end(kChunk);
    std::size_t my_boundary = 0, my_nonmanifold = 0;
    auto close_face = [&](int sharing) {
      my_boundary += sharing == 1;
      my_nonmanifold += sharing > 2;
    };
    for (std::size_t i; (i = next_chunk.fetch_add(1, std::memory_order_relaxed)) < chunks;) {
      const IndexRange r{i * kChunk, std::min(nv, (i + 1) * kChunk)};
      std::uint64_t distinct = 0;
      try {
        uses.clear();
        for (std::size_t v = r.lo; v != r.hi; ++v) {
          constexpr std::size_t kAhead = 2;  // rows: a row's cells are scattered, so fetch early
          if (v + kAhead < nv)
            for (CellId c : topo.vertex_cells.row(v + kAhead)) __builtin_prefetch(&mesh.tets[c]);
          const std::size_t begin = uses.size();
          for (CellId c : topo.vertex_cells.row(v)) gather_bucket_uses(mesh.tets[c], c, static_cast<VertexId>(v), uses);
          // cell_local breaks every tie: the order does not depend on the threads.
          std::sort(uses.begin() + static_cast<std::ptrdiff_t>(begin), uses.end());
          for (std::size_t k = begin; k < uses.size(); ++k) distinct += k == begin || !uses[k].same_face(uses[k - 1]);
          bucket_end[v - r.lo] = static_cast<std::uint32_t>(uses.size());
        }
      } catch (...) {
        publish(i + 1, kFailed);
        throw;
      }
      faces_before[i].wait(kUncounted, std::memory_order_acquire);
      const std::uint64_t first = faces_before[i].load(std::memory_order_acquire);
      if (first == kFailed) {
        publish(i + 1, kFailed);
        continue;
      }
      publish(i + 1, first + distinct);

      // A face's uses are adjacent in its bucket, so how many cells share it is known when its
      // run ends.
      std::uint64_t f = first - 1;
      std::size_t k = 0;
      for (std::size_t v = r.lo; v != r.hi; ++v) {
        int sharing = 0;
        for (const std::size_t end = bucket_end[v - r.lo], begin = k; k < end; ++k) {
          const FaceUse& u = uses[k];
          if (k == begin || !u.same_face(uses[k - 1])) {
            if (k != begin) close_face(sharing);
            ++f;
            topo.faces[f] = {static_cast<VertexId>(v), u.mid, u.hi};
            topo.face_cells[f] = {kNoCell, kNoCell};
            sharing = 0;
          }
          const CellId cell = u.cell_local / 4;
          if (sharing < 2) topo.face_cells[f][sharing] = cell;
          ++sharing;
          topo.cell_faces[cell][u.cell_local % 4] = static_cast<FaceId>(f);
        }
        if (sharing) close_face(sharing);
      }
    }
    boundary += my_boundary;
    nonmanifold += my_nonmanifold;
  });
  const std::size_t nf = faces_before[chunks].load();
  topo.faces.resize(nf);
  topo.face_cells.resize(nf);
  topo.boundary_faces = boundary.load();
  topo.nonmanifold_faces = nonmanifold.load();

  topo.cell_orientation = orient_cells(mesh, topo);
  return topo;
}

}  // namespace zs
