// The span rasteriser covers exactly the pixel centres that the biased edge functions, evaluated
// directly at each centre in 128-bit arithmetic, say are inside: no pixel more, none less.
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "zsweep/raster/face_raster.hpp"

using namespace zs;

namespace {

// The definition, pixel by pixel: E_i = dx·(Y − Y_i) − dy·(X − X_i) + bias ≥ 0 for all three
// edges at the centre (X, Y), with the top-left bias.
bool covered_by_definition(const FaceSetup& f, int x, int y) {
  for (int i = 0; i < 3; ++i) {
    const int j = i == 2 ? 0 : i + 1;
    const Int128 dx = Int128(f.X[j]) - f.X[i], dy = Int128(f.Y[j]) - f.Y[i];
    const Int128 bias = (dy < 0 || (dy == 0 && dx > 0)) ? 0 : -1;
    const Int128 e = dx * (Int128(pixel_centre(y)) - f.Y[i]) - dy * (Int128(pixel_centre(x)) - f.X[i]) + bias;
    if (e < 0) return false;
  }
  return true;
}

FaceSetup face(std::int32_t x0, std::int32_t y0, std::int32_t x1, std::int32_t y1, std::int32_t x2, std::int32_t y2) {
  FaceSetup f{};
  f.X[0] = x0, f.Y[0] = y0, f.X[1] = x1, f.Y[1] = y1, f.X[2] = x2, f.Y[2] = y2;
  if (area2(x0, y0, x1, y1, x2, y2) < 0) std::swap(f.X[1], f.X[2]), std::swap(f.Y[1], f.Y[2]);
  f.tag = 0;
  return f;
}

// Every centre of `clip` once: the spans' pixels against the definition, and each row's
// spans disjoint and in order.
void require_exact(const FaceSetup& f, const PixelRect& clip) {
  std::vector<char> hit(static_cast<std::size_t>(clip.area()), 0);
  int last_row = clip.y0 - 1;
  rasterize_face_spans(
      f, clip,
      [&](int y, int x0, int x1) {
        REQUIRE(y > last_row);  // one span per row, rows ascending
        last_row = y;
        REQUIRE(clip.x0 <= x0);
        REQUIRE(x0 < x1);
        REQUIRE(x1 <= clip.x1);
        for (int x = x0; x < x1; ++x) hit[static_cast<std::size_t>(y - clip.y0) * clip.width() + (x - clip.x0)] = 1;
      },
      FarFaceEdges{});
  for (int y = clip.y0; y < clip.y1; ++y)
    for (int x = clip.x0; x < clip.x1; ++x) {
      INFO("face (" << f.X[0] << "," << f.Y[0] << ") (" << f.X[1] << "," << f.Y[1] << ") (" << f.X[2] << ","
                    << f.Y[2] << ") pixel " << x << "," << y);
      REQUIRE(bool(hit[static_cast<std::size_t>(y - clip.y0) * clip.width() + (x - clip.x0)]) ==
              covered_by_definition(f, x, y));
    }
}

}  // namespace

TEST_CASE("span rasteriser: exactly the centres the edge functions cover, random triangles and clips", "[raster]") {
  std::mt19937 rng(20261212);
  const std::int32_t S = static_cast<std::int32_t>(kSubpixel);
  std::uniform_int_distribution<std::int32_t> coord(-4 * S, 40 * S), small(0, 3 * S);
  std::uniform_int_distribution<int> corner(-2, 30), extent(1, 20);
  // Vertices out to the guard band (±2^13 pixels), where edge functions reach ~2^61.
  std::uniform_int_distribution<std::int32_t> far(-(1 << 29), 1 << 29);
  std::uint64_t covered = 0;
  int narrow = 0, wide = 0;  // faces taking each of the rasteriser's two row paths
  for (int k = 0; k < 5000; ++k) {
    FaceSetup f;
    switch (k % 5) {
      case 4: f = face(far(rng), far(rng), far(rng), far(rng), coord(rng), coord(rng)); break;
      case 0: f = face(coord(rng), coord(rng), coord(rng), coord(rng), coord(rng), coord(rng)); break;
      case 1: {  // sub-pixel to few-pixel triangles, the fine-mesh case
        const std::int32_t x = coord(rng), y = coord(rng);
        f = face(x, y, x + small(rng), y + small(rng), x + small(rng) - S, y + small(rng));
        break;
      }
      case 2: {  // an edge along x or y, vertices on pixel centres: the top-left rule decides
        const std::int32_t x = (corner(rng) * S) + S / 2, y = (corner(rng) * S) + S / 2;
        const std::int32_t w = extent(rng) * S, h = extent(rng) * S;
        f = k % 8 == 2 ? face(x, y, x + w, y, x, y + h) : face(x, y, x + w, y + h, x, y + h);
        break;
      }
      default: {  // slivers: nearly collinear
        const std::int32_t x = coord(rng), y = coord(rng), dx = coord(rng), dy = coord(rng);
        f = face(x, y, x + dx, y + dy, x + dx / 2 + small(rng) / 8, y + dy / 2);
        break;
      }
    }
    if (area2(f.X[0], f.Y[0], f.X[1], f.Y[1], f.X[2], f.Y[2]) == 0) continue;
    const int cx = corner(rng), cy = corner(rng);
    const PixelRect clip{cx, cy, cx + extent(rng), cy + extent(rng)};
    require_exact(f, clip);
    if (const PixelRect r = face_pixel_bounds(f, clip); !r.empty()) ++(r.width() <= kNarrowFace ? narrow : wide);
    for (int y = clip.y0; y < clip.y1; ++y)
      for (int x = clip.x0; x < clip.x1; ++x) covered += covered_by_definition(f, x, y);
  }
  REQUIRE(covered > 10000);  // the clips did meet the triangles
  // Both row paths (per-centre tests for narrow faces, divisions for wide ones) were checked.
  REQUIRE(narrow > 500);
  REQUIRE(wide > 500);
}

TEST_CASE("span rasteriser: faces sharing an edge cover each centre of their union once", "[raster]") {
  const std::int32_t S = static_cast<std::int32_t>(kSubpixel);
  // A square cut along a diagonal through pixel centres, and a fan of four around a centre.
  const std::vector<std::vector<FaceSetup>> meshes = {
      {face(S / 2, S / 2, 10 * S + S / 2, S / 2, 10 * S + S / 2, 10 * S + S / 2),
       face(S / 2, S / 2, 10 * S + S / 2, 10 * S + S / 2, S / 2, 10 * S + S / 2)},
      {face(5 * S + S / 2, 5 * S + S / 2, S, S, 10 * S, S), face(5 * S + S / 2, 5 * S + S / 2, 10 * S, S, 10 * S, 10 * S),
       face(5 * S + S / 2, 5 * S + S / 2, 10 * S, 10 * S, S, 10 * S), face(5 * S + S / 2, 5 * S + S / 2, S, 10 * S, S, S)},
  };
  for (const auto& mesh : meshes) {
    const PixelRect clip{0, 0, 12, 12};
    std::vector<int> count(static_cast<std::size_t>(clip.area()), 0);
    for (const FaceSetup& f : mesh)
      rasterize_face(f, clip, FarFaceEdges{}, [&](int x, int y) { ++count[static_cast<std::size_t>(y) * clip.width() + x]; });
    int inside = 0;
    for (int c : count) {
      REQUIRE(c <= 1);
      inside += c;
    }
    REQUIRE(inside > 60);
  }
}
