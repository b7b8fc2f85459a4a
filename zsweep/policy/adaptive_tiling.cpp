#include "zsweep/policy/adaptive_tiling.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

#include "zsweep/raster/face_setup.hpp"
#include "zsweep/raster/fixed_point.hpp"

namespace zs {
namespace {

// Summed-area table of the cost map: cost of any cell-aligned rectangle in O(1).
struct CostMap {
  int cw, ch, cell, width, height;
  std::vector<double> sat;  // (cw+1)·(ch+1)

  double sum(int i0, int j0, int i1, int j1) const {  // cells [i0,i1)×[j0,j1)
    auto at = [&](int i, int j) { return sat[static_cast<std::size_t>(j) * (cw + 1) + i]; };
    return at(i1, j1) - at(i0, j1) - at(i1, j0) + at(i0, j0);
  }
};

CostMap build_cost_map(const ViewSetup& view, int W, int H, const TileCost& cost, int cell) {
  CostMap m{(W + cell - 1) / cell, (H + cell - 1) / cell, cell, W, H, {}};
  std::vector<double> grid(static_cast<std::size_t>(m.cw) * m.ch, 0.0);
  for (int j = 0; j < m.ch; ++j)
    for (int i = 0; i < m.cw; ++i) {
      const int w = std::min(cell, W - i * cell), h = std::min(cell, H - j * cell);
      grid[static_cast<std::size_t>(j) * m.cw + i] = cost.per_pixel * w * h;
    }
  const PixelRect screen{0, 0, W, H};
  for (FaceId id = 0; id < view.face_count; ++id) {
    const FaceBox f(view, id);
    if (!f.drawn) continue;
    const PixelRect r = face_pixel_bounds(f.X, f.Y, screen);
    if (r.empty()) continue;
    // The face's cost spread over its pixel bounds: per-face overhead plus its covered area.
    const double pixels =
        std::fabs(double(area2(f.X[0], f.Y[0], f.X[1], f.Y[1], f.X[2], f.Y[2]))) / (2.0 * kSubpixel * kSubpixel);
    const double density = (cost.per_face + cost.per_entry * pixels) / double(r.area());
    for (int j = r.y0 / cell; j <= (r.y1 - 1) / cell; ++j)
      for (int i = r.x0 / cell; i <= (r.x1 - 1) / cell; ++i) {
        const int ox = std::min(r.x1, (i + 1) * cell) - std::max(r.x0, i * cell);
        const int oy = std::min(r.y1, (j + 1) * cell) - std::max(r.y0, j * cell);
        grid[static_cast<std::size_t>(j) * m.cw + i] += density * ox * oy;
      }
  }
  m.sat.assign(static_cast<std::size_t>(m.cw + 1) * (m.ch + 1), 0.0);
  for (int j = 0; j < m.ch; ++j)
    for (int i = 0; i < m.cw; ++i)
      m.sat[static_cast<std::size_t>(j + 1) * (m.cw + 1) + i + 1] = grid[static_cast<std::size_t>(j) * m.cw + i] +
                                                                    m.sat[static_cast<std::size_t>(j) * (m.cw + 1) + i + 1] +
                                                                    m.sat[static_cast<std::size_t>(j + 1) * (m.cw + 1) + i] -
                                                                    m.sat[static_cast<std::size_t>(j) * (m.cw + 1) + i];
  return m;
}

struct CellRect {
  int i0, j0, i1, j1;
  double cost;
  bool operator<(const CellRect& o) const { return cost < o.cost; }
};

// The cut of r that best halves its cost (prefix cost is monotone along the longer axis);
// false when r is one cell wide along it.
bool split_in_two(const CostMap& m, const CellRect& r, CellRect& a, CellRect& b, int stride = 1) {
  const bool wide = r.i1 - r.i0 >= r.j1 - r.j0;
  const int lo = wide ? r.i0 : r.j0, hi = wide ? r.i1 : r.j1;
  const int first = (lo / stride + 1) * stride;  // cuts on multiples of the stride only
  if (first >= hi) return false;
  int best = first;
  double best_gap = INFINITY;
  for (int k = first; k < hi; k += stride) {
    const double left = wide ? m.sum(r.i0, r.j0, k, r.j1) : m.sum(r.i0, r.j0, r.i1, k);
    const double gap = std::fabs(2 * left - r.cost);
    if (gap < best_gap) {
      best_gap = gap;
      best = k;
    }
  }
  a = r;
  b = r;
  if (wide) a.i1 = b.i0 = best;
  else a.j1 = b.j0 = best;
  a.cost = m.sum(a.i0, a.j0, a.i1, a.j1);
  b.cost = m.sum(b.i0, b.j0, b.i1, b.j1);
  return true;
}

// Costliest first: the dynamic scheduler then approximates longest-processing-time order.
void sort_costliest_first(std::vector<CellRect>& tiles) {
  std::sort(tiles.begin(), tiles.end(), [](const CellRect& a, const CellRect& b) {
    return a.cost != b.cost ? a.cost > b.cost : (a.j0 != b.j0 ? a.j0 < b.j0 : a.i0 < b.i0);
  });
}

constexpr std::size_t kMaxTiles = 1 << 14;

// Greedy scheduling ends unevenly by up to the cost of the tiles handed out last. Splitting
// every tile that costs more than 1/kTailProcessors of the work scheduled after it makes the
// tail taper geometrically, so that up to kTailProcessors workers still finish together
// (guided self-scheduling, but fixed in the tiling and so the same for every thread count).
// It adds about kTailProcessors·ln(total / smallest tile) small tiles, down to half a cell
// (the cost map is kept at half the cell size for it; the main split cuts on whole cells).
// Stopping at 2×2 cells left Post's last tiles ~4x costlier and its imbalance above 64x64
// uniform tiles' at 10-30 processors; whole 8-px cells still lost at 3 of 252 points
// (reports/results/repro/adaptive.md), and 4-px cells for the main split too lost Post 512².
constexpr double kTailProcessors = 128;
constexpr int kTailMinCells = 1;

void taper_tail(const CostMap& m, std::vector<CellRect>& tiles) {
  for (;;) {
    sort_costliest_first(tiles);
    std::vector<CellRect> next;
    bool split = false;
    double after = 0;  // cost scheduled after tile i
    for (std::size_t i = tiles.size(); i-- > 0;) {
      CellRect a, b;
      const CellRect& r = tiles[i];
      if (r.cost * kTailProcessors > after && (r.i1 - r.i0) * (r.j1 - r.j0) >= kTailMinCells &&
          tiles.size() + next.size() < kMaxTiles && split_in_two(m, r, a, b)) {
        next.push_back(a);
        next.push_back(b);
        split = true;
      } else {
        next.push_back(tiles[i]);
      }
      after += tiles[i].cost;
    }
    tiles.swap(next);
    if (!split) break;
  }
  sort_costliest_first(tiles);
}

}  // namespace

AdaptiveTiles adaptive_tiles(const ViewSetup& view, int W, int H, double max_share, const TileCost& cost, int cell) {
  // The map is kept at half the cell size: the main split cuts on whole cells, the tail may
  // split a costly cell once more.
  const int fine = std::max(1, cell / 2), stride = cell / fine;
  const CostMap m = build_cost_map(view, W, H, cost, fine);
  const double total = m.sum(0, 0, m.cw, m.ch);
  const double limit = max_share * total;
  std::priority_queue<CellRect> open;
  std::vector<CellRect> done;
  open.push({0, 0, m.cw, m.ch, total});
  while (!open.empty()) {
    const CellRect r = open.top();
    open.pop();
    CellRect a, b;
    if (r.cost <= limit || open.size() + done.size() + 1 >= kMaxTiles || !split_in_two(m, r, a, b, stride)) {
      done.push_back(r);
      continue;
    }
    open.push(a);
    open.push(b);
  }
  taper_tail(m, done);
  AdaptiveTiles out;
  for (const CellRect& r : done) {
    out.tiles.push_back({r.i0 * fine, r.j0 * fine, std::min(W, r.i1 * fine), std::min(H, r.j1 * fine)});
    out.estimated_s.push_back(r.cost);
  }
  return out;
}

}  // namespace zs
