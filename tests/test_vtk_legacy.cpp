// Tests of the VTK legacy reader and writer: exact ASCII and binary round trips, hand-written
// files exercising cell skipping, array choice, FIELD/METADATA/CELL_DATA, the 5.1 layout and gzip.
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <zlib.h>

#include "datasets/input_error.hpp"
#include "datasets/off_format.hpp"
#include "datasets/vtk_legacy.hpp"
#include "test_support.hpp"

namespace {

using namespace zs;
using Catch::Matchers::Contains;

bool identical(const TetMesh& a, const TetMesh& b) {
  const auto same = [](const auto& x, const auto& y) {
    return x.size() == y.size() && (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0);
  };
  return same(a.points, b.points) && same(a.scalars, b.scalars) && same(a.tets, b.tets);
}

// Big-endian binary sections between text lines.
struct Bytes {
  std::string s;
  Bytes& text(const std::string& t) { s += t; return *this; }
  Bytes& be32(std::uint32_t v) {
    for (int sh = 24; sh >= 0; sh -= 8) s += static_cast<char>(v >> sh);
    return *this;
  }
  Bytes& be64(std::uint64_t v) { return be32(static_cast<std::uint32_t>(v >> 32)).be32(static_cast<std::uint32_t>(v)); }
  Bytes& f32(float v) { return be32(std::bit_cast<std::uint32_t>(v)); }
  Bytes& f64(double v) { return be64(std::bit_cast<std::uint64_t>(v)); }
};

void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void write_gzip(const std::filesystem::path& p, const std::string& bytes) {
  gzFile f = gzopen(p.string().c_str(), "wb");
  REQUIRE(f != nullptr);
  REQUIRE(gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size())) == static_cast<int>(bytes.size()));
  REQUIRE(gzclose(f) == Z_OK);
}

// Five points, two tets, a triangle and a vertex; a vector, a scalar and FIELD arrays on the
// points; an integer array on the cells; VTK 8's METADATA after an array.
const std::string kMixedAscii =
    "# vtk DataFile Version 2.0\n"
    "mixed cells\n"
    "ASCII\n"
    "\n"
    "DATASET UNSTRUCTURED_GRID\n"
    "FIELD FieldData 1\n"
    "TIME 1 1 double\n"
    "0.5\n"
    "POINTS 5 float\n"
    "0 0 0  1 0 0  0 1 0\n"
    "0 0 1  1 1 1\n"
    "CELLS 4 16\n"
    "4 0 1 2 3\n"
    "3 0 1 2\n"
    "1 4\n"
    "4 1 2 3 4\n"
    "CELL_TYPES 4\n"
    "10 5 1 10\n"
    "CELL_DATA 4\n"
    "SCALARS cell%20id int 1\n"
    "LOOKUP_TABLE default\n"
    "7 8 9 10\n"
    "POINT_DATA 5\n"
    "VECTORS vel float\n"
    "3 4 0  0 0 0  1 0 0  0 2 0  0 0 -5\n"
    "METADATA\n"
    "INFORMATION 1\n"
    "NAME L2_NORM_RANGE LOCATION vtkDataArray\n"
    "DATA 2 0 5\n"
    "\n"
    "SCALARS temp double\n"
    "LOOKUP_TABLE default\n"
    "10 11 12 13 14\n"
    "FIELD FieldData 2\n"
    "pressure 1 5 float\n"
    "-1 -2 -3 -4 -5\n"
    "coords 2 5 float\n"
    "0 0 1 1 2 2 3 3 4 4\n";

}  // namespace

TEST_CASE("write_vtk_legacy then read_vtk_legacy is exact, ASCII and binary", "[readers][vtk]") {
  const auto dir = zs::test::scratch_dir("vtk-roundtrip");
  TetMesh awkward;
  awkward.points = {{1.0 / 3, -0.0, 1e-300}, {5e-324, 1e300, -2.5}, {M_PI, 1.0000000000000002, 0.1}, {7, 8, 9}};
  awkward.scalars = {0.2, -1e-17, 123456789.123456789, 0.19999999999999998};
  awkward.tets = {{0, 1, 2, 3}, {3, 2, 1, 0}};
  const TetMesh spx = read_off(zs::test::shared_data("spx.off"));
  for (const TetMesh& m : {spx, awkward}) {
    for (bool binary : {false, true}) {
      INFO((binary ? "binary" : "ascii"));
      const auto path = (dir / (binary ? "b.vtk" : "a.vtk")).string();
      write_vtk_legacy(path, m, binary);
      const VtkReadResult r = read_vtk_legacy_result(path);
      REQUIRE(identical(r.mesh, m));
      REQUIRE(r.scalar_name == "scalar");
      REQUIRE(r.warnings.empty());
    }
  }
  REQUIRE_THROWS_AS(write_vtk_legacy((dir / "x.vtk.gz").string(), awkward, false), InputError);
}

TEST_CASE("VTK: non-volume cells are skipped and counted, arrays chosen by name", "[readers][vtk]") {
  const VtkReadResult r = parse_vtk_legacy(kMixedAscii, "mixed.vtk");
  REQUIRE(r.mesh.points.size() == 5);
  REQUIRE(r.mesh.tets == std::vector<Tet>{{0, 1, 2, 3}, {1, 2, 3, 4}});
  REQUIRE(r.skipped_cells == 2);
  REQUIRE(r.warnings.size() == 1);
  REQUIRE_THAT(r.warnings[0], Contains("triangle") && Contains("vertex"));
  // No field named: the first 1-component point array, although VECTORS came first.
  REQUIRE(r.scalar_name == "temp");
  REQUIRE(r.mesh.scalars == std::vector<double>{10, 11, 12, 13, 14});
  // A 3-component array gives its magnitude.
  const VtkReadResult v = parse_vtk_legacy(kMixedAscii, "mixed.vtk", "vel");
  REQUIRE(v.mesh.scalars == std::vector<double>{5, 0, 1, 2, 5});
  // FIELD arrays of the point data count too.
  REQUIRE(parse_vtk_legacy(kMixedAscii, "mixed.vtk", "pressure").mesh.scalars ==
          std::vector<double>{-1, -2, -3, -4, -5});
  // A name that is missing, or that names an array of the wrong shape, is refused with a list.
  REQUIRE_THROWS_WITH(parse_vtk_legacy(kMixedAscii, "mixed.vtk", "rho"),
                      Contains("mixed.vtk:23:") && Contains("vel, temp, pressure, coords"));
  REQUIRE_THROWS_WITH(parse_vtk_legacy(kMixedAscii, "mixed.vtk", "coords"), Contains("2 components"));
  // Cell arrays are never point scalars.
  REQUIRE_THROWS_WITH(parse_vtk_legacy(kMixedAscii, "mixed.vtk", "cell id"), Contains("no point array named"));
}

TEST_CASE("VTK: with only a vector array, its magnitude is the scalar", "[readers][vtk]") {
  const std::string text =
      "# vtk DataFile Version 3.0\nv\nASCII\nDATASET UNSTRUCTURED_GRID\n"
      "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\n"
      "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n"
      "POINT_DATA 4\nNORMALS n float\n0 0 1 0 3 4 1 0 0 0 0 0\n";
  const VtkReadResult r = parse_vtk_legacy(text, "v.vtk");
  REQUIRE(r.scalar_name == "n");
  REQUIRE(r.mesh.scalars == std::vector<double>{1, 5, 1, 0});
}

TEST_CASE("VTK 5.1 OFFSETS/CONNECTIVITY layout, ASCII and binary, plain and gzip'd", "[readers][vtk]") {
  const auto dir = zs::test::scratch_dir("vtk-51");
  // A unit cube as one hexahedron plus a tet on top of it.
  const std::vector<Vec3> pts{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1},
                              {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {0.5, 0.5, 2}};
  const std::vector<std::int64_t> offsets{0, 8, 12};
  const std::vector<std::int64_t> conn{0, 1, 2, 3, 4, 5, 6, 7, 4, 5, 6, 8};
  std::string ascii = "# vtk DataFile Version 5.1\nvtk output\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 9 float\n";
  Bytes bin;
  bin.text("# vtk DataFile Version 5.1\nvtk output\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 9 float\n");
  for (const Vec3& p : pts) {
    ascii += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
    bin.f32(float(p.x)).f32(float(p.y)).f32(float(p.z));
  }
  ascii += "CELLS 3 12\nOFFSETS vtktypeint64\n0 8 12\nCONNECTIVITY vtktypeint64\n";
  bin.text("\nCELLS 3 12\nOFFSETS vtktypeint64\n");
  for (auto o : offsets) bin.be64(static_cast<std::uint64_t>(o));
  bin.text("\nCONNECTIVITY vtktypeint64\n");
  for (auto c : conn) {
    ascii += std::to_string(c) + " ";
    bin.be64(static_cast<std::uint64_t>(c));
  }
  ascii += "\nCELL_TYPES 2\n12\n10\nPOINT_DATA 9\nSCALARS h unsigned_char 1\nLOOKUP_TABLE default\n";
  bin.text("\nCELL_TYPES 2\n").be32(12).be32(10);
  bin.text("\nPOINT_DATA 9\nSCALARS h unsigned_char 1\nLOOKUP_TABLE default\n");
  for (int i = 0; i < 9; ++i) {
    ascii += std::to_string(200 + i) + "\n";
    bin.s += static_cast<char>(200 + i);
  }
  bin.text("\nMETADATA\nINFORMATION 0\n\n");
  write_bytes(dir / "a.vtk", ascii);
  write_bytes(dir / "b.vtk", bin.s);
  write_gzip(dir / "b.vtk.gz", bin.s);
  const TetMesh a = read_vtk_legacy((dir / "a.vtk").string());
  REQUIRE(a.tets.size() == 7);  // ids 0..7 cut every face through 0 or 6: 6 tets, plus the tet
  REQUIRE(a.tets.back() == Tet{4, 5, 6, 8});
  REQUIRE(a.scalars[8] == 208);
  REQUIRE(identical(read_vtk_legacy((dir / "b.vtk").string()), a));
  REQUIRE(identical(read_vtk_legacy((dir / "b.vtk.gz").string(), "h"), a));
}

TEST_CASE("VTK binary: float points, integer scalars, skipped sections between", "[readers][vtk]") {
  Bytes b;
  b.text("# vtk DataFile Version 3.0\nbinary\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n");
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f}) b.f32(v);
  b.text("\nCELLS 2 9\n").be32(4).be32(0).be32(1).be32(2).be32(3).be32(3).be32(0).be32(1).be32(2);
  b.text("\nCELL_TYPES 2\n").be32(10).be32(5);
  b.text("\nCELL_DATA 2\nCOLOR_SCALARS rgb 3\n").text("abcdef");
  b.text("\nPOINT_DATA 4\nTEXTURE_COORDINATES uv 2 float\n");
  for (int i = 0; i < 8; ++i) b.f32(0.5f);
  b.text("\nSCALARS id short\n").be32(0xFFFE0002u).be32(0x00030004u);  // -2, 2, 3, 4 as int16
  b.text("\nLOOKUP_TABLE mytable 2\n").text("\x01\x02\x03\x04\x05\x06\x07\x08");
  b.text("\nTENSORS t double\n");
  for (int i = 0; i < 36; ++i) b.f64(1.0);
  b.text("\n");
  const VtkReadResult r = parse_vtk_legacy(b.s, "bin.vtk");
  REQUIRE(r.mesh.points[1] == Vec3{1, 0, 0});
  REQUIRE(r.mesh.tets == std::vector<Tet>{{0, 1, 2, 3}});
  REQUIRE(r.skipped_cells == 1);
  REQUIRE(r.scalar_name == "id");
  REQUIRE(r.mesh.scalars == std::vector<double>{-2, 2, 3, 4});
}
