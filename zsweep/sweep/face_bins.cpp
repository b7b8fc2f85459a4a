#include "zsweep/sweep/face_bins.hpp"

#include <algorithm>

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

FaceBins bin_faces(const ViewSetup& view, const std::vector<PixelRect>& tiles, int width, int height) {
  FaceBins bins;
  std::vector<std::uint64_t> cursors;
  bin_faces(view, tiles, width, height, bins, cursors);
  return bins;
}

std::size_t bin_faces(const ViewSetup& view, const std::vector<PixelRect>& tiles, int width, int height, FaceBins& bins,
                      std::vector<std::uint64_t>& count) {
  const TileLocator loc(tiles, width, height);
  const PixelRect screen{0, 0, width, height};
  const std::size_t nf = view.face_count, nt = tiles.size();
  // A parallel counting sort over fixed chunks of faces: chunk c writes its faces of tile t
  // after those of chunks < c, so each bin lists its faces in id order, as one pass would.
  constexpr std::size_t kChunkFaces = 1 << 16;
  const std::size_t chunks = std::max<std::size_t>(1, (nf + kChunkFaces - 1) / kChunkFaces);
  count.assign(chunks * nt, 0);  // then each chunk's write cursor per tile
  // Each face's corners are read from the view twice (count, then place): cheaper than a
  // per-face array of bounds, which would cost what the set-ups it replaced did.
  std::vector<std::size_t> undrawn(chunks, 0);
  auto each_face_tile = [&](std::size_t c, std::vector<std::uint32_t>& stamp, auto&& emit) {
    for (std::size_t f = c * kChunkFaces, end = std::min(nf, f + kChunkFaces); f < end; ++f) {
      if (view.face_cells[f][0] == kNoCell) continue;
      const FaceBox box(view, static_cast<FaceId>(f));
      if (!box.drawn) {
        ++undrawn[c];
        continue;
      }
      const PixelRect r = face_pixel_bounds(box.X, box.Y, screen);
      if (r.empty()) continue;
      loc.for_each_cell(r, [&](std::uint32_t t) {
        if (stamp[t] == f) return;  // an adaptive tile spans several cells
        stamp[t] = static_cast<std::uint32_t>(f);
        emit(t, static_cast<std::uint32_t>(f), box);
      });
    }
  };
  auto for_each_chunk = [&](auto&& pass) {
    parallel_for(0, chunks, 1, [&](const auto& range) {
      std::vector<std::uint32_t> stamp(nt, ~0u);
      for (std::size_t c = range.begin(); c != range.end(); ++c) pass(c, stamp);
    });
  };
  for_each_chunk([&](std::size_t c, std::vector<std::uint32_t>& stamp) {
    std::uint64_t* mine = &count[c * nt];
    each_face_tile(c, stamp, [&](std::uint32_t t, std::uint32_t, const FaceBox&) { ++mine[t]; });
  });
  bins.offsets.assign(nt + 1, 0);
  std::uint64_t at = 0;
  for (std::size_t t = 0; t < nt; ++t) {
    for (std::size_t c = 0; c < chunks; ++c) {
      const std::uint64_t n = count[c * nt + t];
      count[c * nt + t] = at;
      at += n;
    }
    bins.offsets[t + 1] = at;
  }
  // Every item is rewritten below: a reused array that must grow is replaced, not copied, and
  // sized exactly, so a turntable's bins hold its largest view once rather than twice.
  if (bins.items.capacity() < at) {
    decltype(bins.items)().swap(bins.items);
    bins.items.reserve(at);
  }
  bins.items.resize(at);
  for_each_chunk([&](std::size_t c, std::vector<std::uint32_t>& stamp) {
    std::uint64_t* cursor = &count[c * nt];
    each_face_tile(c, stamp, [&](std::uint32_t t, std::uint32_t f, const FaceBox& box) {
      bins.items[cursor[t]++] = depth_key(box.near, f);
    });
  });
  std::size_t total = 0;
  for (std::size_t n : undrawn) total += n / 2;  // each pass counted them
  return total;
}

}  // namespace zs
