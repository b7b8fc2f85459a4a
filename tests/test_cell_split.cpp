// Tests of cell_split: each split tiles its cell with positive tets and cuts every quad face
// along its smallest-id diagonal, and whole grids of split cells come out conforming.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "datasets/cell_split.hpp"
#include "datasets/off_format.hpp"
#include "datasets/vtk_legacy.hpp"
#include "test_support.hpp"

namespace {

using namespace zs;
using Tri = std::array<VertexId, 3>;

Tri sorted_tri(VertexId a, VertexId b, VertexId c) {
  Tri t{a, b, c};
  std::sort(t.begin(), t.end());
  return t;
}

std::array<Tri, 4> faces_of(const Tet& t) {
  return {sorted_tri(t[1], t[2], t[3]), sorted_tri(t[0], t[2], t[3]), sorted_tri(t[0], t[1], t[3]),
          sorted_tri(t[0], t[1], t[2])};
}

double vol6(const std::vector<Vec3>& p, const Tet& t) { return signed_volume6(p[t[0]], p[t[1]], p[t[2]], p[t[3]]); }

// Unit cube in VTK hexahedron order.
const std::vector<Vec3> kCube{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const std::vector<std::vector<int>> kCubeFaces{{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                               {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
// A VTK wedge: base (0,1,2) faces away from (3,4,5).
const std::vector<Vec3> kWedge{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 1}, {1, 0, 1}};
const std::vector<std::vector<int>> kWedgeFaces{{0, 1, 2}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
const std::vector<Vec3> kPyramid{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
const std::vector<std::vector<int>> kPyramidFaces{{0, 1, 2, 3}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};

enum class Cell { kHex, kWedge, kPyramid };

std::vector<Tet> split(Cell cell, const std::vector<VertexId>& ids) {
  std::vector<Tet> out;
  if (cell == Cell::kHex) split_hexahedron(std::span<const VertexId, 8>(ids.data(), 8), out);
  if (cell == Cell::kWedge) split_wedge(std::span<const VertexId, 6>(ids.data(), 6), out);
  if (cell == Cell::kPyramid) split_pyramid(std::span<const VertexId, 5>(ids.data(), 5), out);
  return out;
}

// Splits the cell with corner l numbered ids[l] and checks tiling, orientation and the rule.
// Returns the tet count.
std::size_t check_split(Cell cell, const std::vector<Vec3>& corners, const std::vector<std::vector<int>>& faces,
                        double volume6, const std::vector<VertexId>& ids) {
  std::vector<Vec3> p(corners.size());
  for (std::size_t l = 0; l < ids.size(); ++l) p[ids[l]] = corners[l];
  const std::vector<Tet> tets = split(cell, ids);
  double total = 0;
  std::map<Tri, int> uses;
  for (const Tet& t : tets) {
    const double v = vol6(p, t);
    REQUIRE(v > 0);
    total += v;
    for (const Tri& f : faces_of(t)) ++uses[f];
  }
  REQUIRE(total == Approx(volume6).epsilon(1e-12));
  // Faces of the tets on a cell face tile it as the rule says; the others pair up inside.
  std::size_t on_cell_faces = 0;
  for (const auto& face : faces) {
    std::vector<VertexId> g;
    for (int l : face) g.push_back(ids[l]);
    std::vector<Tri> found;
    for (const auto& [f, n] : uses)
      if (std::all_of(f.begin(), f.end(), [&](VertexId v) { return std::find(g.begin(), g.end(), v) != g.end(); })) {
        REQUIRE(n == 1);
        found.push_back(f);
      }
    on_cell_faces += found.size();
    if (g.size() == 3) {
      REQUIRE(found.size() == 1);
      continue;
    }
    REQUIRE(found.size() == 2);
    const std::size_t s = std::min_element(g.begin(), g.end()) - g.begin();
    const VertexId lo = g[s], across = g[(s + 2) % 4];
    for (const Tri& f : found) {
      REQUIRE(std::find(f.begin(), f.end(), lo) != f.end());
      REQUIRE(std::find(f.begin(), f.end(), across) != f.end());
    }
  }
  std::size_t paired = 0;
  for (const auto& [f, n] : uses) paired += n == 2;
  REQUIRE(on_cell_faces + paired == uses.size());
  return tets.size();
}

std::size_t factorial_perms(Cell cell, const std::vector<Vec3>& corners, const std::vector<std::vector<int>>& faces,
                            double volume6, std::map<std::size_t, std::size_t>& by_count) {
  std::vector<VertexId> ids(corners.size());
  std::iota(ids.begin(), ids.end(), 0);
  std::size_t n = 0;
  do {
    ++by_count[check_split(cell, corners, faces, volume6, ids)];
    ++n;
  } while (std::next_permutation(ids.begin(), ids.end()));
  return n;
}

// ---- whole grids, through the readers ----

struct Grid {
  std::vector<Vec3> points;
  std::vector<std::pair<int, std::vector<VertexId>>> cells;  // VTK type, corners
};

// 2x2x2 unit cubes over [0,2]^3 with vertex ids shuffled, so that the smallest-id corner and
// diagonal land everywhere; `centres` adds a vertex at each cube centre (for pyramids).
struct GridBuilder {
  std::vector<VertexId> id_of;  // grid point → shuffled id
  Grid grid;
  GridBuilder(unsigned seed, bool centres) {
    const std::size_t n = 27 + (centres ? 8 : 0);
    id_of.resize(n);
    std::iota(id_of.begin(), id_of.end(), 0);
    std::mt19937 rng(seed);
    std::shuffle(id_of.begin(), id_of.end(), rng);
    grid.points.resize(n);
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) grid.points[id_of[i + 3 * (j + 3 * k)]] = Vec3{double(i), double(j), double(k)};
    if (centres)
      for (int c = 0; c < 8; ++c)
        grid.points[id_of[27 + c]] = Vec3{(c & 1) + 0.5, ((c >> 1) & 1) + 0.5, ((c >> 2) & 1) + 0.5};
  }
  // The hexahedron corners of cube (i,j,k), VTK order.
  std::array<VertexId, 8> cube(int i, int j, int k) const {
    auto v = [&](int a, int b, int c) { return id_of[(i + a) + 3 * ((j + b) + 3 * (k + c))]; };
    return {v(0, 0, 0), v(1, 0, 0), v(1, 1, 0), v(0, 1, 0), v(0, 0, 1), v(1, 0, 1), v(1, 1, 1), v(0, 1, 1)};
  }
  VertexId centre(int i, int j, int k) const { return id_of[27 + i + 2 * j + 4 * k]; }
};

Grid make_grid(int vtk_type, unsigned seed) {
  GridBuilder b(seed, vtk_type == 14);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        const auto h = b.cube(i, j, k);
        auto& cells = b.grid.cells;
        if (vtk_type == 12) cells.push_back({12, {h.begin(), h.end()}});
        if (vtk_type == 11) cells.push_back({11, {h[0], h[1], h[3], h[2], h[4], h[5], h[7], h[6]}});
        if (vtk_type == 13) {
          // Two prisms on the cube's 0-2 / 4-6 diagonal plane, bases facing away from the tops.
          cells.push_back({13, {h[0], h[2], h[1], h[4], h[6], h[5]}});
          cells.push_back({13, {h[0], h[3], h[2], h[4], h[7], h[6]}});
        }
        if (vtk_type == 14) {
          // Six pyramids from the centre, each base listed with its normal towards the centre.
          const int inward[6][4] = {{0, 1, 2, 3}, {7, 6, 5, 4}, {0, 4, 5, 1}, {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}};
          for (const auto& f : inward) cells.push_back({14, {h[f[0]], h[f[1]], h[f[2]], h[f[3]], b.centre(i, j, k)}});
        }
      }
  return b.grid;
}

std::string vtk_ascii(const Grid& g) {
  std::string s = "# vtk DataFile Version 3.0\ngrid\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  s += "POINTS " + std::to_string(g.points.size()) + " float\n";
  for (const Vec3& p : g.points) s += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  std::size_t size = 0;
  for (const auto& c : g.cells) size += 1 + c.second.size();
  s += "CELLS " + std::to_string(g.cells.size()) + " " + std::to_string(size) + "\n";
  for (const auto& c : g.cells) {
    s += std::to_string(c.second.size());
    for (VertexId v : c.second) {
      s += ' ';  // not " " + to_string(v): GCC 12 warns falsely (-Wrestrict) on that
      s += std::to_string(v);
    }
    s += '\n';
  }
  s += "CELL_TYPES " + std::to_string(g.cells.size()) + "\n";
  for (const auto& c : g.cells) s += std::to_string(c.first) + "\n";
  s += "POINT_DATA " + std::to_string(g.points.size()) + "\nSCALARS s float\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < g.points.size(); ++i) s += std::to_string(i) + "\n";
  return s;
}

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// Every face used once lies on the boundary of [lo,hi]^3, none is used more than twice, and the
// tets are positive and fill the volume.
void require_conforming_box(const TetMesh& m, double lo, double hi) {
  std::map<Tri, int> uses;
  double total = 0;
  for (const Tet& t : m.tets) {
    const double v = vol6(m.points, t);
    REQUIRE(v > 0);
    total += v;
    for (const Tri& f : faces_of(t)) ++uses[f];
  }
  REQUIRE(total / 6 == Approx(std::pow(hi - lo, 3)).epsilon(1e-12));
  std::size_t interior = 0, boundary = 0;
  for (const auto& [f, n] : uses) {
    REQUIRE(n <= 2);
    if (n == 2) {
      ++interior;
      continue;
    }
    bool on_box = false;
    for (int a = 0; a < 3; ++a) {
      const double c0 = m.points[f[0]][a], c1 = m.points[f[1]][a], c2 = m.points[f[2]][a];
      on_box = on_box || (c0 == c1 && c1 == c2 && (c0 == lo || c0 == hi));
    }
    INFO("face " << f[0] << " " << f[1] << " " << f[2] << " used once but inside the box");
    REQUIRE(on_box);
    ++boundary;
  }
  REQUIRE(interior > 0);
  // Each of the 6 sides is 4 unit squares of 2 triangles.
  REQUIRE(boundary == 6 * 4 * 2);
}

}  // namespace

TEST_CASE("hexahedron split: every corner numbering tiles the cube conformingly", "[readers][cell_split]") {
  std::map<std::size_t, std::size_t> by_count;
  REQUIRE(factorial_perms(Cell::kHex, kCube, kCubeFaces, 6.0, by_count) == 40320);
  // Both decompositions occur, and nothing else.
  REQUIRE(by_count.size() == 2);
  REQUIRE(by_count.count(5) == 1);
  REQUIRE(by_count.count(6) == 1);
}

TEST_CASE("wedge and pyramid splits: every corner numbering", "[readers][cell_split]") {
  std::map<std::size_t, std::size_t> wedge_counts, pyramid_counts;
  REQUIRE(factorial_perms(Cell::kWedge, kWedge, kWedgeFaces, 3.0, wedge_counts) == 720);
  REQUIRE(factorial_perms(Cell::kPyramid, kPyramid, kPyramidFaces, 2.0, pyramid_counts) == 120);
  REQUIRE(wedge_counts == std::map<std::size_t, std::size_t>{{3, 720}});
  REQUIRE(pyramid_counts == std::map<std::size_t, std::size_t>{{2, 120}});
}

TEST_CASE("hexahedron split stays positive on distorted convex hexes", "[readers][cell_split]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);
  std::vector<VertexId> ids(8);
  std::iota(ids.begin(), ids.end(), 0);
  for (int shape = 0; shape < 300; ++shape) {
    std::vector<Vec3> p(8);
    std::shuffle(ids.begin(), ids.end(), rng);
    for (int l = 0; l < 8; ++l) p[ids[l]] = kCube[l] + Vec3{jitter(rng), jitter(rng), jitter(rng)};
    for (const Tet& t : split(Cell::kHex, ids)) REQUIRE(vol6(p, t) > 0);
  }
}

TEST_CASE("a collapsed cell keeps only tets with four distinct ids", "[readers][cell_split]") {
  // A hexahedron whose top face shrank to an edge (4==7, 5==6), as some meshers write wedges.
  const std::vector<VertexId> ids{0, 1, 2, 3, 4, 5, 5, 4};
  const std::vector<Tet> tets = split(Cell::kHex, ids);
  REQUIRE(!tets.empty());
  for (const Tet& t : tets)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < a; ++b) REQUIRE(t[a] != t[b]);
  // The voxel ordering maps onto the hexahedron's.
  std::vector<Tet> v, h;
  const std::array<VertexId, 8> vox{10, 11, 12, 13, 14, 15, 16, 17};
  const std::array<VertexId, 8> hex{10, 11, 13, 12, 14, 15, 17, 16};
  split_voxel(std::span<const VertexId, 8>(vox), v);
  split_hexahedron(std::span<const VertexId, 8>(hex), h);
  REQUIRE(v == h);
}

TEST_CASE("VTK grids of hexahedra, voxels, wedges and pyramids read back conforming", "[readers][cell_split]") {
  const auto dir = zs::test::scratch_dir("cell-split-grid");
  for (int type : {12, 11, 13, 14}) {
    for (unsigned seed = 1; seed <= 12; ++seed) {
      INFO("VTK cell type " << type << ", shuffle seed " << seed);
      const Grid g = make_grid(type, seed);
      const auto path = dir / ("grid" + std::to_string(type) + "_" + std::to_string(seed) + ".vtk");
      write_text(path, vtk_ascii(g));
      const VtkReadResult r = read_vtk_legacy_result(path.string());
      REQUIRE(r.skipped_cells == 0);
      REQUIRE(r.warnings.empty());
      REQUIRE(r.mesh.points.size() == g.points.size());
      require_conforming_box(r.mesh, 0.0, 2.0);
      const std::size_t per_cell = type == 13 ? 3 : type == 14 ? 2 : 0;
      if (per_cell) REQUIRE(r.mesh.tets.size() == per_cell * g.cells.size());
    }
  }
}

TEST_CASE(".off hexahedron lines read back as a conforming tet mesh", "[readers][cell_split]") {
  const auto dir = zs::test::scratch_dir("cell-split-off");
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const Grid g = make_grid(12, seed);
    std::string text = std::to_string(g.points.size()) + " " + std::to_string(g.cells.size()) + "\n";
    for (const Vec3& p : g.points) text += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + " 1\n";
    for (const auto& c : g.cells) {
      for (VertexId v : c.second) text += std::to_string(v) + " ";
      text += "\n";
    }
    const auto path = dir / ("hexes" + std::to_string(seed) + ".off");
    write_text(path, text);
    INFO("shuffle seed " << seed);
    require_conforming_box(read_off(path.string()), 0.0, 2.0);
  }
}
