// Tests of the .off reader and writer: SPX exactly as SOURCES.md documents it, lossless round
// trips (plain and gzip'd), the header and layout variants, and read_mesh_file's dispatch.
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "datasets/input_error.hpp"
#include "datasets/mesh_file.hpp"
#include "datasets/off_format.hpp"
#include "datasets/vtk_legacy.hpp"
#include "test_support.hpp"

namespace {

using namespace zs;

// Bitwise, so that -0.0 and 0.0 differ.
bool identical(const TetMesh& a, const TetMesh& b) {
  const auto same = [](const auto& x, const auto& y) {
    return x.size() == y.size() && (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0);
  };
  return same(a.points, b.points) && same(a.scalars, b.scalars) && same(a.tets, b.tets);
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

TetMesh awkward_mesh() {
  TetMesh m;
  const double tiny = std::numeric_limits<double>::denorm_min();
  m.points = {{1.0 / 3, -0.0, 1e-300}, {tiny, 1e300, -2.5}, {M_PI, std::nextafter(1.0, 2.0), 0.1}, {7, 8, 9}};
  m.scalars = {0.2, -1e-17, 123456789.123456789, std::nextafter(0.2, 0.0)};
  m.tets = {{0, 1, 2, 3}, {3, 2, 1, 0}};
  return m;
}

}  // namespace

TEST_CASE("spx.off reads with the documented counts, range and orientation", "[readers][off]") {
  const std::string path = zs::test::shared_data("spx.off");
  const TetMesh m = read_off(path);
  REQUIRE(m.vertex_count() == 2896);
  REQUIRE(m.cell_count() == 12936);
  const ScalarRange r = scalar_range(m);
  REQUIRE(r.lo == 0.2);
  REQUIRE(r.hi == 1.0);
  const MeshCheck c = check_mesh(m);
  REQUIRE(c.ok());
  REQUIRE(c.negative_cells == 12924);
  REQUIRE(c.positive_cells == 12);
  REQUIRE(c.zero_volume_cells == 0);
  // First vertex and last tet as SOURCES.md shows them.
  REQUIRE(m.points[0] == Vec3{6.08829, 1.79584, -7.23956});
  REQUIRE(m.scalars[0] == 0.2);
  REQUIRE(m.tets.back() == Tet{543, 764, 542, 765});
  const Bounds b = mesh_bounds(m);
  REQUIRE(b.lo == Vec3{4.06067, 0.0, -8.67});
  REQUIRE(b.hi == Vec3{10.0, 6.94658, 0.725});
}

TEST_CASE("write_off then read_off reproduces the mesh bit for bit", "[readers][off]") {
  const auto dir = zs::test::scratch_dir("off-roundtrip");
  const TetMesh spx = read_off(zs::test::shared_data("spx.off"));
  for (const TetMesh& m : {spx, awkward_mesh()}) {
    write_off((dir / "m.off").string(), m);
    write_off((dir / "m.off.gz").string(), m);
    REQUIRE(identical(read_off((dir / "m.off").string()), m));
    REQUIRE(identical(read_off((dir / "m.off.gz").string()), m));
    const std::string gz = slurp(dir / "m.off.gz");
    REQUIRE(gz.size() > 2);
    REQUIRE(static_cast<unsigned char>(gz[0]) == 0x1f);
    REQUIRE(static_cast<unsigned char>(gz[1]) == 0x8b);
  }
  // Shortest round-trip numbers: SPX's values come back as written.
  const std::string text = format_off(spx);
  REQUIRE(text.rfind("2896 12936\n6.08829 1.79584 -7.23956 0.2\n", 0) == 0);
  // No temporary is left behind by the atomic write.
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  REQUIRE(files == 2);
}

TEST_CASE(".off header and layout variants all read the same mesh", "[readers][off]") {
  const std::string body = "0 0 0 1\n1 0 0 2\n0 1 0 3\n0 0 1 4\n0 1 2 3\n";
  const TetMesh want = parse_off("4 1\n" + body, "want");
  REQUIRE(want.points[3] == Vec3{0, 0, 1});
  REQUIRE(want.scalars[2] == 3);
  REQUIRE(want.tets == std::vector<Tet>{{0, 1, 2, 3}});
  const std::vector<std::string> variants{
      "4\n1\n" + body,                                                       // ZSWEEP's two-line header
      "# made by hand\n\n  4   1  \n# vertices\n" + body + "\n\n",           // comments, blanks, spaces
      "4 1\r\n0 0 0 1\r\n1 0 0 2\r\n0 1 0 3\r\n0 0 1 4\r\n0 1 2 3\r\n",       // CRLF
      "4 1\n0 0 0 1\n1 0 0 2\n0 1 0 3\n0 0 1 4\n0 1 2 3",                    // no final newline
      "4\t1\n0.0\t0e0 0 +1\n1 0 0 2.0\n0 1.0 0 3\n0 0 1 4\n0 1 2 3\n",      // tabs, '+', exponents
  };
  for (const std::string& v : variants) {
    INFO(v);
    REQUIRE(identical(parse_off(v, "variant"), want));
  }
  // An empty mesh is legal.
  REQUIRE(parse_off("0 0\n", "empty").cell_count() == 0);
}

TEST_CASE("read_mesh_file picks the reader from the name, then from the content", "[readers][off]") {
  const auto dir = zs::test::scratch_dir("mesh-file");
  const TetMesh m = awkward_mesh();
  write_off((dir / "a.OFF").string(), m);
  write_off((dir / "b.toff.gz").string(), m);
  write_off((dir / "no_extension").string(), m);
  write_vtk_legacy((dir / "c.vtk").string(), m, true);
  write_vtk_legacy((dir / "vtk_content.dat").string(), m, false);
  for (const char* name : {"a.OFF", "b.toff.gz", "no_extension", "c.vtk", "vtk_content.dat"}) {
    INFO(name);
    REQUIRE(identical(read_mesh_file((dir / name).string()), m));
  }
  std::vector<std::string> warnings;
  read_mesh_file((dir / "a.OFF").string(), {"density", "", &warnings});
  REQUIRE(warnings.size() == 1);

  // PLOT3D: by q_path, whatever the grid file is called.
  const std::string xyz = zs::test::shared_data("plot3d/bluntfinxyz.bin");
  const std::string q = zs::test::shared_data("plot3d/bluntfinq.bin");
  REQUIRE(read_mesh_file(xyz, {"energy", q}).vertex_count() == 40960);
  REQUIRE_THROWS_WITH(read_mesh_file(xyz), Catch::Matchers::Contains("q_path"));

  write_text(dir / "mystery.dat", "solid cube\nfacet normal 0 0 1\n");
  REQUIRE_THROWS_AS(read_mesh_file((dir / "mystery.dat").string()), InputError);
  REQUIRE_THROWS_WITH(read_mesh_file((dir / "mystery.dat").string()),
                      Catch::Matchers::Contains("mystery.dat") && Catch::Matchers::Contains("unknown mesh format"));
}
