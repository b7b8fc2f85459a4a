#include "zsweep/sweep/face_bins.hpp"

#include <algorithm>

namespace zs {
namespace {

// Tiles as cells of the grid formed by all their edges, so any partition of the screen (the
// uniform one or the adaptive kd splits) is located by two binary searches.
struct TileLocator {
  std::vector<int> xs, ys;
  std::vector<std::uint32_t> cell_tile;

  TileLocator(const std::vector<PixelRect>& tiles) {
    for (const PixelRect& t : tiles) {
      xs.push_back(t.x0); xs.push_back(t.x1);
      ys.push_back(t.y0); ys.push_back(t.y1);
    }
    for (auto* v : {&xs, &ys}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
    cell_tile.assign((xs.size() - 1) * (ys.size() - 1), 0);
    for (std::uint32_t t = 0; t < tiles.size(); ++t) {
      const PixelRect& r = tiles[t];
      for (int j = cell(ys, r.y0); j < cell(ys, r.y1); ++j)
        for (int i = cell(xs, r.x0); i < cell(xs, r.x1); ++i) cell_tile[j * (xs.size() - 1) + i] = t;
    }
  }
  static int cell(const std::vector<int>& cuts, int v) {
    return static_cast<int>(std::upper_bound(cuts.begin(), cuts.end(), v) - cuts.begin()) - 1;
  }
  // Calls emit(tile) for each cell the pixel range [x0,x1)×[y0,y1) meets (tiles may repeat).
  template <class Emit>
  void for_each_cell(const PixelRect& r, Emit&& emit) const {
    const int i0 = cell(xs, r.x0), i1 = cell(xs, r.x1 - 1);
    const int j0 = cell(ys, r.y0), j1 = cell(ys, r.y1 - 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) emit(cell_tile[j * (xs.size() - 1) + i]);
  }
};

}  // namespace

Csr bin_faces(const ViewSetup& view, const std::vector<PixelRect>& tiles, int width, int height) {
  const TileLocator loc(tiles);
  const PixelRect screen{0, 0, width, height};
  const std::size_t nf = view.faces.size();
  std::vector<std::uint32_t> stamp(tiles.size(), ~0u);
  Csr bins;
  std::vector<std::uint64_t> count(tiles.size(), 0);
  auto for_each_tile = [&](auto&& emit) {
    for (std::size_t f = 0; f < nf; ++f) {
      const FaceSetup& fs = view.faces[f];
      if (fs.empty()) continue;
      const PixelRect r = face_pixel_bounds(fs, screen);
      if (r.empty()) continue;
      loc.for_each_cell(r, [&](std::uint32_t t) {
        if (stamp[t] == f) return;
        stamp[t] = static_cast<std::uint32_t>(f);
        emit(t, static_cast<std::uint32_t>(f));
      });
    }
  };
  for_each_tile([&](std::uint32_t t, std::uint32_t) { ++count[t]; });
  bins.offsets.assign(tiles.size() + 1, 0);
  for (std::size_t t = 0; t < tiles.size(); ++t) bins.offsets[t + 1] = bins.offsets[t] + count[t];
  bins.items.resize(bins.offsets.back());
  std::vector<std::uint64_t> cursor(bins.offsets.begin(), bins.offsets.end() - 1);
  std::fill(stamp.begin(), stamp.end(), ~0u);
  for_each_tile([&](std::uint32_t t, std::uint32_t f) { bins.items[cursor[t]++] = f; });
  return bins;
}

}  // namespace zs
