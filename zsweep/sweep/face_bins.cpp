#include "zsweep/sweep/face_bins.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>

#include "zsweep/core/worker_pool.hpp"
#include "zsweep/raster/face_setup.hpp"
#include "zsweep/sweep/sweep_key.hpp"

namespace zs {
namespace {

// Tiles as cells of the grid formed by all their edges, so any partition of the screen (the
// uniform one or the adaptive kd splits) is located by a table lookup per coordinate.
struct TileLocator {
  std::vector<int> x_cell, y_cell;  // pixel coordinate (0 … size) → grid column / row
  int columns = 0;
  std::vector<std::uint32_t> cell_tile;

  TileLocator(const std::vector<PixelRect>& tiles, int width, int height) {
    std::vector<int> xs, ys;
    for (const PixelRect& t : tiles) {
      xs.push_back(t.x0); xs.push_back(t.x1);
      ys.push_back(t.y0); ys.push_back(t.y1);
    }
    for (auto* v : {&xs, &ys}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
    x_cell = cells(xs, width);
    y_cell = cells(ys, height);
    columns = static_cast<int>(xs.size()) - 1;
    cell_tile.assign(std::size_t(columns) * (ys.size() - 1), 0);
    for (std::uint32_t t = 0; t < tiles.size(); ++t) {
      const PixelRect& r = tiles[t];
      for (int j = y_cell[r.y0]; j < y_cell[r.y1]; ++j)
        for (int i = x_cell[r.x0]; i < x_cell[r.x1]; ++i) cell_tile[std::size_t(j) * columns + i] = t;
    }
  }
  // For each v in [0, size]: the last cut ≤ v.
  static std::vector<int> cells(const std::vector<int>& cuts, int size) {
    std::vector<int> cell(std::size_t(size) + 1);
    for (int v = 0; v <= size; ++v)
      cell[v] = static_cast<int>(std::upper_bound(cuts.begin(), cuts.end(), v) - cuts.begin()) - 1;
    return cell;
  }
  // Calls emit(tile) for each cell the pixel range [x0,x1)×[y0,y1) meets (tiles may repeat).
  template <class Emit>
  void for_each_cell(const PixelRect& r, Emit&& emit) const {
    const int i0 = x_cell[r.x0], i1 = x_cell[r.x1 - 1];
    const int j0 = y_cell[r.y0], j1 = y_cell[r.y1 - 1];
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) emit(cell_tile[std::size_t(j) * columns + i]);
  }
};

}  // namespace

std::size_t FaceBins::size() const {
  std::size_t n = 0;
  for (std::size_t c = 0; c < chunks; ++c) n += chunk_offsets[c * (tiles + 1) + tiles];
  return n;
}

std::size_t FaceBins::bytes() const {
  std::size_t b = chunk_offsets.capacity() * sizeof(std::uint32_t);
  for (const auto& k : chunk_keys) b += k.capacity() * sizeof(std::uint64_t);
  return b;
}

std::size_t FaceBins::scratch_bytes() const {
  std::size_t b = 0;
  for (const auto& s : scratch)
    b += s.value.listed.capacity() * sizeof(Listed) +
         (s.value.stamp.capacity() + s.value.count.capacity()) * sizeof(std::uint32_t);
  return b;
}

std::size_t bin_faces(const ViewSetup& view, const std::vector<PixelRect>& tiles, int width, int height, FaceBins& bins) {
  const TileLocator loc(tiles, width, height);
  const PixelRect screen{0, 0, width, height};
  const std::size_t nf = view.face_count, nt = tiles.size();
  constexpr std::size_t kChunkFaces = FaceBins::kChunkFaces;
  const std::size_t chunks = (nf + kChunkFaces - 1) / kChunkFaces;
  bins.tiles = nt;
  bins.chunks = chunks;
  if (bins.chunk_keys.size() < chunks) bins.chunk_keys.resize(chunks);
  bins.chunk_offsets.resize(chunks * (nt + 1));
  std::vector<std::size_t> undrawn(chunks, 0);
  // Chunks handed out by a shared counter, as parallel_for does, but to workers that know their
  // index: each fills its own scratch.
  const int workers = static_cast<int>(std::clamp<std::size_t>(chunks, 1, std::max(1, current_concurrency())));
  if (bins.scratch.size() < static_cast<std::size_t>(workers)) bins.scratch.resize(workers);
  std::atomic<std::size_t> next{0};
  WorkerPool::shared().run(workers, [&](int w) {
    FaceBins::Scratch& scratch = bins.scratch[w].value;
    std::vector<FaceBins::Listed>& listed = scratch.listed;
    std::vector<std::uint32_t>& stamp = scratch.stamp;
    std::vector<std::uint32_t>& count = scratch.count;
    // Face ids repeat from frame to frame: every stamp is reset.
    stamp.assign(nt, ~0u);
    count.resize(nt + 1);
    for (std::size_t c; (c = next.fetch_add(1, std::memory_order_relaxed)) < chunks;) {
      listed.clear();
      for (std::size_t f = c * kChunkFaces, end = std::min(nf, f + kChunkFaces); f < end; ++f) {
        if (view.face_cells[f][0] == kNoCell) continue;
        const FaceBox box(view, static_cast<FaceId>(f));
        if (!box.drawn) {
          ++undrawn[c];
          continue;
        }
        const PixelRect r = face_pixel_bounds(box.X, box.Y, screen);
        if (r.empty()) continue;
        const std::uint64_t key = depth_key(box.near, static_cast<std::uint32_t>(f));
        loc.for_each_cell(r, [&](std::uint32_t t) {
          if (stamp[t] == f) return;  // an adaptive tile spans several cells
          stamp[t] = static_cast<std::uint32_t>(f);
          listed.push_back({t, key});
        });
      }
      // The chunk's keys by tile, in the order listed (ascending id): a counting sort.
      std::fill(count.begin(), count.end(), 0u);
      for (const FaceBins::Listed& l : listed) ++count[l.tile + 1];
      for (std::size_t t = 0; t < nt; ++t) count[t + 1] += count[t];
      std::copy(count.begin(), count.end(), bins.chunk_offsets.begin() + static_cast<std::ptrdiff_t>(c * (nt + 1)));
      BigVector<std::uint64_t>& keys = bins.chunk_keys[c];
      keys.resize(listed.size());
      for (const FaceBins::Listed& l : listed) keys[count[l.tile]++] = l.key;
    }
  });
  std::size_t total = 0;
  for (std::size_t n : undrawn) total += n;
  return total;
}

}  // namespace zs
