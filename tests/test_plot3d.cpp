// Tests of the PLOT3D reader: Blunt Fin and LOX Post reproduce the derived .off.gz files tet for
// tet, and a small synthetic grid checks every field formula, IBLANK detection and conformity.
#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "datasets/off_format.hpp"
#include "datasets/plot3d.hpp"
#include "test_support.hpp"

namespace {

using namespace zs;
using Catch::Matchers::Contains;

// The derived files print float32 values with %.9g, which is lossless: those must be equal as
// float32. Velocity magnitude, though, was computed in double and printed with %.9g, so it is
// NOT float32-exact there: rounding the printed decimal to float32 differs by one ulp from
// float32(our double) for 1,243 of post's points (double rounding). For such derived scalars
// the exact test is that our double, printed the same way, gives the same text.
double as_printed(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return std::strtod(buf, nullptr);
}

void require_matches_derived(const TetMesh& m, const TetMesh& d, bool scalar_from_double) {
  REQUIRE(m.vertex_count() == d.vertex_count());
  REQUIRE(m.cell_count() == d.cell_count());
  std::size_t point_mismatches = 0, scalar_mismatches = 0, tet_mismatches = 0;
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    for (int a = 0; a < 3; ++a) point_mismatches += float(m.points[i][a]) != float(d.points[i][a]);
    scalar_mismatches += scalar_from_double ? as_printed(m.scalars[i]) != d.scalars[i]
                                            : float(m.scalars[i]) != float(d.scalars[i]);
  }
  for (std::size_t c = 0; c < m.cell_count(); ++c) tet_mismatches += m.tets[c] != d.tets[c];
  REQUIRE(point_mismatches == 0);
  REQUIRE(scalar_mismatches == 0);
  REQUIRE(tet_mismatches == 0);
}

struct Be {
  std::string s;
  Be& i32(std::int32_t v) {
    const auto u = static_cast<std::uint32_t>(v);
    for (int sh = 24; sh >= 0; sh -= 8) s += static_cast<char>(u >> sh);
    return *this;
  }
  Be& f32(float v) { return i32(std::bit_cast<std::int32_t>(v)); }
};

void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

constexpr int kNi = 4, kNj = 3, kNk = 3;

// A sheared, stretched (still right-handed) box: exercises the orientation swap nowhere, but
// makes every point distinct.
Vec3 grid_point(int i, int j, int k) { return {i * 1.0 + 0.25 * j, j * 2.0, k * 0.5 + 0.125 * i}; }
std::array<float, 5> q_values(int i, int j, int k) {
  return {1.0f + i + j, 0.5f * i - 1, 0.25f * j, -0.5f * k, 10.0f + i + 2 * j + 3 * k};
}

std::string synthetic_xyz(bool iblank) {
  Be b;
  b.i32(kNi).i32(kNj).i32(kNk);
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < kNk; ++k)
      for (int j = 0; j < kNj; ++j)
        for (int i = 0; i < kNi; ++i) b.f32(float(grid_point(i, j, k)[a]));
  if (iblank)
    for (int p = 0; p < kNi * kNj * kNk; ++p) b.i32(p % 2 ? 1 : -1);
  return b.s;
}

std::string synthetic_q(std::size_t trailing) {
  Be b;
  b.i32(kNi).i32(kNj).i32(kNk).f32(0.5f).f32(0).f32(1e6f).f32(2);
  for (int f = 0; f < 5; ++f)
    for (int k = 0; k < kNk; ++k)
      for (int j = 0; j < kNj; ++j)
        for (int i = 0; i < kNi; ++i) b.f32(q_values(i, j, k)[f]);
  b.s.append(trailing, '\0');
  return b.s;
}

}  // namespace

TEST_CASE("PLOT3D Blunt Fin density reproduces derived/bluntfin_tet5_rho.off.gz", "[readers][plot3d]") {
  const auto t0 = std::chrono::steady_clock::now();
  const TetMesh m = read_plot3d(zs::test::shared_data("plot3d/bluntfinxyz.bin"),
                                zs::test::shared_data("plot3d/bluntfinq.bin"), "density");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  REQUIRE(m.vertex_count() == 40960);
  REQUIRE(m.cell_count() == 187395);
  const MeshCheck c = check_mesh(m);
  REQUIRE(c.zero_volume_cells == 77);
  REQUIRE(c.negative_cells == 0);
  const ScalarRange r = scalar_range(m);
  REQUIRE(float(r.lo) == 0.1926f);
  REQUIRE(float(r.hi) == 4.9775f);
  require_matches_derived(m, read_off(zs::test::shared_data("derived/bluntfin_tet5_rho.off.gz")), false);
  WARN("bluntfin PLOT3D read: " << seconds << " s");
}

TEST_CASE("PLOT3D LOX Post velocity magnitude reproduces derived/post_tet5_vmag.off.gz", "[readers][plot3d]") {
  const TetMesh m = read_plot3d(zs::test::shared_data("plot3d/postxyz.bin"),
                                zs::test::shared_data("plot3d/postq.bin"), "velocity-magnitude");
  REQUIRE(m.vertex_count() == 109744);
  REQUIRE(m.cell_count() == 513375);
  const MeshCheck c = check_mesh(m);
  REQUIRE(c.zero_volume_cells == 0);
  REQUIRE(c.negative_cells == 0);
  const auto t0 = std::chrono::steady_clock::now();
  const TetMesh d = read_off(zs::test::shared_data("derived/post_tet5_vmag.off.gz"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  require_matches_derived(m, d, true);
  WARN("post_tet5_vmag.off.gz read: " << seconds << " s");
}

TEST_CASE("PLOT3D fields, vertex order, IBLANK and trailing bytes on a synthetic grid", "[readers][plot3d]") {
  const auto dir = zs::test::scratch_dir("plot3d-synthetic");
  write_bytes(dir / "g.xyz", synthetic_xyz(false));
  write_bytes(dir / "gi.xyz", synthetic_xyz(true));
  write_bytes(dir / "g.q", synthetic_q(0));
  write_bytes(dir / "gt.q", synthetic_q(484));
  const std::string xyz = (dir / "g.xyz").string(), q = (dir / "g.q").string();

  REQUIRE(plot3d_field_names() == std::vector<std::string>{"density", "momentum-x", "momentum-y", "momentum-z",
                                                            "energy", "velocity-magnitude", "pressure"});
  std::map<std::string, std::function<double(const std::array<float, 5>&)>> formula{
      {"density", [](const auto& v) { return double(v[0]); }},
      {"momentum-x", [](const auto& v) { return double(v[1]); }},
      {"momentum-y", [](const auto& v) { return double(v[2]); }},
      {"momentum-z", [](const auto& v) { return double(v[3]); }},
      {"energy", [](const auto& v) { return double(v[4]); }},
      {"velocity-magnitude",
       [](const auto& v) { return std::sqrt(double(v[1]) * v[1] + double(v[2]) * v[2] + double(v[3]) * v[3]) / v[0]; }},
      {"pressure",
       [](const auto& v) {
         const double m2 = double(v[1]) * v[1] + double(v[2]) * v[2] + double(v[3]) * v[3];
         return 0.4 * (v[4] - 0.5 * m2 / v[0]);
       }},
  };
  for (const auto& [field, f] : formula) {
    INFO(field);
    const TetMesh m = read_plot3d(xyz, q, field);
    REQUIRE(m.vertex_count() == std::size_t(kNi * kNj * kNk));
    REQUIRE(m.cell_count() == std::size_t(5 * (kNi - 1) * (kNj - 1) * (kNk - 1)));
    for (int k = 0; k < kNk; ++k)
      for (int j = 0; j < kNj; ++j)
        for (int i = 0; i < kNi; ++i) {
          const std::size_t v = i + kNi * (j + kNj * k);
          const Vec3 want = grid_point(i, j, k);
          REQUIRE(m.points[v] == Vec3{double(float(want.x)), double(float(want.y)), double(float(want.z))});
          REQUIRE(m.scalars[v] == Approx(f(q_values(i, j, k))).epsilon(1e-12));
        }
  }
  // IBLANK present, or trailing bytes after q: the same mesh.
  const TetMesh base = read_plot3d(xyz, q, "pressure");
  const TetMesh with_iblank = read_plot3d((dir / "gi.xyz").string(), (dir / "gt.q").string(), "pressure");
  REQUIRE(with_iblank.points == base.points);
  REQUIRE(with_iblank.scalars == base.scalars);
  REQUIRE(with_iblank.tets == base.tets);

  // Every tet is positive and the parity split is conforming: faces used at most twice.
  std::map<std::array<VertexId, 3>, int> uses;
  for (const Tet& t : base.tets) {
    REQUIRE(signed_volume6(base.points[t[0]], base.points[t[1]], base.points[t[2]], base.points[t[3]]) > 0);
    for (int skip = 0; skip < 4; ++skip) {
      std::array<VertexId, 3> f{};
      for (int a = 0, n = 0; a < 4; ++a)
        if (a != skip) f[n++] = t[a];
      std::sort(f.begin(), f.end());
      ++uses[f];
    }
  }
  std::size_t boundary = 0;
  for (const auto& [f, n] : uses) {
    REQUIRE(n <= 2);
    boundary += n == 1;
  }
  // Each boundary quad of the grid is two triangles.
  REQUIRE(boundary == std::size_t(2 * 2 * ((kNi - 1) * (kNj - 1) + (kNj - 1) * (kNk - 1) + (kNi - 1) * (kNk - 1))));

  REQUIRE_THROWS_WITH(read_plot3d(xyz, q, "mach"),
                      Contains("g.q") && Contains("unknown PLOT3D field 'mach'") && Contains("velocity-magnitude"));
}
