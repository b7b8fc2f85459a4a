#include "zsweep/render/empty_space.hpp"

#include <algorithm>
#include <atomic>

#include "zsweep/core/worker_pool.hpp"

namespace zs {
namespace {

// The closed interval of `intervals` (sorted, disjoint) holding [lo, hi], or end.
auto holding(const std::vector<TfPieces::Interval>& intervals, double lo, double hi) {
  // The interval that could hold lo: the last one starting at or below it.
  auto it = std::upper_bound(intervals.begin(), intervals.end(), lo,
                             [](double s, const TfPieces::Interval& i) { return s < i.lo; });
  if (it == intervals.begin()) return intervals.end();
  --it;
  return hi <= it->hi ? it : intervals.end();
}

}  // namespace

EmptySpace find_empty_space(const Scene& scene, const MeshTopology& topo) {
  return find_empty_space(scene, topo, TfPieces(scene.tf));
}

EmptySpace find_empty_space(const Scene& scene, const MeshTopology& topo, const TfPieces& pieces) {
  EmptySpace out;
  const std::vector<TfPieces::Interval>& invisible = pieces.invisible();
  const std::vector<TfPieces::Interval>& uniform = pieces.uniform_emission();
  if (invisible.empty() && uniform.empty()) return out;
  const TetMesh& mesh = *scene.mesh;
  // Per cell: its id, its region's label, or kNoCell (invisible).
  BigVector<CellId> label(mesh.cell_count());
  std::atomic<std::size_t> skipped{0}, merged{0};
  parallel_for(0, mesh.cell_count(), 8192, [&](const auto& r) {
    std::size_t local_skipped = 0, local_merged = 0;
    for (std::size_t c = r.begin(); c != r.end(); ++c) {
      double lo = scene.range.normalise(mesh.scalars[mesh.tets[c][0]]), hi = lo;
      for (int k = 1; k < 4; ++k) {
        const double s = scene.range.normalise(mesh.scalars[mesh.tets[c][k]]);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
      CellId l = static_cast<CellId>(c);
      if (holding(invisible, lo, hi) != invisible.end()) {
        l = kNoCell;
        ++local_skipped;
      } else if (const auto u = holding(uniform, lo, hi); u != uniform.end()) {
        l = uniform_region_label(static_cast<std::size_t>(u - uniform.begin()));
        ++local_merged;
      }
      label[c] = l;
    }
    skipped += local_skipped;
    merged += local_merged;
  });
  out.cells_skipped = skipped.load();
  out.cells_merged = merged.load();
  if (!out.active()) return out;
  out.hidden.resize(mesh.cell_count());
  parallel_for(0, mesh.cell_count(), 8192, [&](const auto& r) {
    for (std::size_t c = r.begin(); c != r.end(); ++c) out.hidden[c] = label[c] == kNoCell;
  });
  const std::size_t nf = topo.face_count();
  out.face_cells.resize(nf);
  std::atomic<std::size_t> faces{0};
  parallel_for(0, nf, 8192, [&](const auto& r) {
    std::size_t local = 0;
    for (std::size_t f = r.begin(); f != r.end(); ++f) {
      const std::array<CellId, 2>& c = topo.face_cells[f];
      CellId a = label[c[0]], b = c[1] == kNoCell ? kNoCell : label[c[1]];
      if (a == b) a = b = kNoCell;  // both invisible, or one region on both sides
      out.face_cells[f] = a != kNoCell ? std::array<CellId, 2>{a, b} : std::array<CellId, 2>{b, kNoCell};
      local += a == kNoCell && b == kNoCell;
    }
    faces += local;
  });
  out.faces_skipped = faces.load();
  return out;
}

}  // namespace zs
