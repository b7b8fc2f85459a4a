// Malformed inputs, generated here: every reader must refuse each with an InputError that names
// the file and the line ("FILE:N:") or byte offset ("FILE: byte N:") where it went wrong.
#include <bit>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <zlib.h>

#include "datasets/input_error.hpp"
#include "datasets/off_format.hpp"
#include "datasets/plot3d.hpp"
#include "datasets/vtk_legacy.hpp"
#include "test_support.hpp"

namespace {

using namespace zs;
using Catch::Matchers::Contains;

void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string gzip_bytes(const std::string& plain) {
  uLongf size = compressBound(static_cast<uLong>(plain.size())) + 32;
  std::string out(size, '\0');
  z_stream z{};
  REQUIRE(deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) == Z_OK);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(plain.data()));
  z.avail_in = static_cast<uInt>(plain.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  REQUIRE(deflate(&z, Z_FINISH) == Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

// `where` is ":N:" or " byte N:", appended to the path; `what` a phrase of the message.
void require_refused(const std::function<void()>& read, const std::string& path, const std::string& where,
                     const std::string& what) {
  INFO(path << " should fail at '" << where << "' with '" << what << "'");
  REQUIRE_THROWS_AS(read(), InputError);
  const std::string at = where[0] == ':' ? path + where : path + ":" + where;
  REQUIRE_THROWS_WITH(read(), Contains(at) && Contains(what));
}

struct TextCase {
  std::string file, content, where, what;
};

// Vertex lines long enough that the header's byte-count check passes and the reader itself
// must notice what is missing.
const std::string kV = "0.0000000000 0.0000000000 0.0000000000 1.0000000000\n";
const std::string kVerts = "0.5 0 0 1\n0 1 0 1\n0 0 1 1\n1 1 1 1\n";

const std::vector<TextCase> kOffCases{
    {"empty.off", "", ":1:", "empty file"},
    {"blank.off", "\n\n# only a comment\n\n", ":5:", "empty file"},
    {"word_header.off", "four 1\n", ":1:", "expected a vertex count, got 'four'"},
    {"negative_count.off", "4 -1\n" + kVerts, ":1:", "negative tet count -1"},
    {"giant_count.off", "4000000000 1\n0 0 0 0\n", ":1:", "absurd vertex count 4000000000"},
    {"overpromise.off", "# big\n2000000000\n2000000000\n" + kVerts, ":2:", "header promises 2000000000 vertices"},
    {"few_vertices.off", "4 1\n" + kV + kV, ":4:", "unexpected end of file while reading vertex 2 of 4"},
    {"few_tets.off", "4 3\n" + kV + kV + kV + kV + "0 1 2 3\n", ":7:", "unexpected end of file while reading tet 1 of 3"},
    {"cut_mid_line.off", "4 1\n" + kV + kV + kV + "0.000000000 1.00000000 2.0000000", ":5:",
     "unexpected end of file while reading vertex 3 of 4 (expected scalar)"},
    {"short_vertex.off", "4 1\n" + kV + "0 0 0\n" + kV + kV + "0 1 2 3\n", ":3:",
     "line ends early: expected scalar in vertex 1 of 4"},
    {"extra_tet.off", "4 1\n" + kVerts + "0 1 2 3\n1 2 3 0\n", ":7:", "unexpected content after the last record"},
    {"index_range.off", "4 1\n" + kVerts + "0 1 2 4\n", ":6:", "vertex index 4 out of range (4 vertices) in tet 0 of 1"},
    {"negative_index.off", "4 1\n" + kVerts + "0 1 -2 3\n", ":6:", "negative vertex index -2"},
    {"nan.off", "4 1\nnan 0 0 1\n0 1 0 1\n0 0 1 1\n1 1 1 1\n0 1 2 3\n", ":2:", "non-finite x coordinate"},
    {"inf.off", "4 1\n0.5 0 0 1\n0 inf 0 1\n0 0 1 1\n1 1 1 1\n0 1 2 3\n", ":3:", "non-finite y coordinate"},
    {"overflow.off", "4 1\n0.5 0 0 1\n0 1 0 1\n0 0 1e999 1\n1 1 1 1\n0 1 2 3\n", ":4:", "is out of range"},
    {"word_coordinate.off", "4 1\n0.5 0 0 1\n0 1 0 1\n0 0 zero 1\n1 1 1 1\n0 1 2 3\n", ":4:",
     "expected z coordinate, got 'zero' in vertex 2 of 4"},
    {"glued_token.off", "4 1\n0.5 0 0 12abc\n0 1 0 1\n0 0 1 1\n1 1 1 1\n0 1 2 3\n", ":2:",
     "expected scalar, got '12abc'"},
    {"vertex_garbage.off", "4 1\n0.5 0 0 1 junk\n0 1 0 1\n0 0 1 1\n1 1 1 1\n0 1 2 3\n", ":2:",
     "unexpected 'junk' after vertex 0 of 4"},
    {"tet_garbage.off", "4 1\n" + kVerts + "0 1 2 3 x\n", ":6:", "expected a vertex index, got 'x'"},
    {"nine_indices.off", "4 1\n" + kVerts + "0 1 2 3 0 1 2 3 0\n", ":6:", "unexpected '0' after hexahedron 0 of 1"},
    {"float_index.off", "4 1\n" + kVerts + "0 1 2 3.0\n", ":6:", "expected a vertex index, got '3.0'"},
    {"repeated.off", "4 1\n" + kVerts + "0 1 1 3\n", ":6:", "tet repeats vertex 1"},
    {"binary_junk.off", std::string("4 1\n\x01\x02\xff", 7) + kV + kV + kV + kV, ":2:", "got '\\x01\\x02\\xff"},
};

std::string vtk_text(const std::string& points, const std::string& cells, const std::string& types,
                     const std::string& data) {
  return "# vtk DataFile Version 3.0\nbad\nASCII\nDATASET UNSTRUCTURED_GRID\n" + points + cells + types + data;
}
const std::string kPoints = "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\n";     // lines 5-6
const std::string kCells = "CELLS 1 5\n4 0 1 2 3\n";                          // lines 7-8
const std::string kTypes = "CELL_TYPES 1\n10\n";                              // lines 9-10
const std::string kData = "POINT_DATA 4\nSCALARS s float 1\nLOOKUP_TABLE default\n1 2 3 4\n";  // 11-14

const std::vector<TextCase> kVtkCases{
    {"magic.vtk", "# vtk DataFile Versoin 3.0\nbad\nASCII\n", ":1:", "not a VTK legacy file"},
    {"empty.vtk", "", ":1:", "not a VTK legacy file"},
    {"polydata.vtk", "# vtk DataFile Version 3.0\nbad\nASCII\nDATASET POLYDATA\n", ":4:",
     "unsupported dataset type 'POLYDATA'"},
    {"format.vtk", "# vtk DataFile Version 3.0\nbad\nHEX\n", ":3:", "expected ASCII or BINARY"},
    {"field.vtk", vtk_text(kPoints, kCells, kTypes, kData), ":11:", "no point array named 'rho'; available: s"},
    // At the end of the file: the line after the last newline.
    {"no_point_data.vtk", vtk_text(kPoints, kCells, kTypes, ""), ":11:", "no point scalars"},
    {"cell_index.vtk", vtk_text(kPoints, "CELLS 1 5\n4 0 1 2 9\n", kTypes, kData), ":8:",
     "point index 9 out of range (4 points)"},
    {"cell_negative.vtk", vtk_text(kPoints, "CELLS 1 5\n4 0 -1 2 3\n", kTypes, kData), ":8:",
     "point index -1 out of range"},
    {"cells_more.vtk", vtk_text(kPoints, "CELLS 1 10\n4 0 1 2 3\n4 0 1 2 3\n", kTypes, kData), ":9:",
     "CELLS holds more than the 1 cells"},
    {"cells_count.vtk", vtk_text(kPoints, "CELLS 1 5\n7 0 1 2 3\n", kTypes, kData), ":8:", "claims 7 corners"},
    {"types_count.vtk", vtk_text(kPoints, kCells, "CELL_TYPES 2\n10 10\n", kData), ":9:",
     "CELL_TYPES lists 2 cells but CELLS has 1"},
    {"hex_corners.vtk", vtk_text(kPoints, kCells, "CELL_TYPES 1\n12\n", kData), ":10:",
     "hexahedron (type 12) with 4 corners, not 8"},
    {"only_triangles.vtk", vtk_text(kPoints, "CELLS 1 4\n3 0 1 2\n", "CELL_TYPES 1\n5\n", kData), ":9:",
     "no tetrahedra"},
    {"points_word.vtk", vtk_text("POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 one\n", kCells, kTypes, kData), ":6:",
     "expected a coordinate, got 'one'"},
    {"points_nan.vtk", vtk_text("POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 nan\n", kCells, kTypes, kData), ":6:",
     "non-finite coordinate of point 3"},
    {"points_cut.vtk", "# vtk DataFile Version 3.0\nbad\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n0 0 0 1\n",
     ":5:", "POINTS promises 12 values"},
    {"points_eof.vtk",
     "# vtk DataFile Version 3.0\nbad\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 0.00000000\n",
     ":7:", "unexpected end of file while reading POINTS value 10 of 12"},
    {"point_data_count.vtk", vtk_text(kPoints, kCells, kTypes, "POINT_DATA 5\n"), ":11:",
     "POINT_DATA has 5 values but POINTS has 4"},
    {"data_type.vtk", vtk_text("POINTS 4 quad\n", kCells, kTypes, kData), ":5:", "unknown data type 'quad'"},
    {"keyword.vtk", vtk_text(kPoints, kCells, kTypes, "POINT_DATA 4\nSCALAR s float\n"), ":12:",
     "unknown section keyword 'SCALAR'"},
    {"cells_first.vtk", vtk_text("", kCells, kTypes, kData), ":5:", "CELLS before POINTS"},
    {"giant_points.vtk", vtk_text("POINTS 4000000000 float\n", kCells, kTypes, kData), ":5:",
     "absurd point count 4000000000"},
    {"huge_points.vtk", vtk_text("POINTS 2000000000 float\n", kCells, kTypes, kData), ":5:",
     "POINTS promises 6000000000 values"},
    {"scalar_nan.vtk", vtk_text(kPoints, kCells, kTypes, "POINT_DATA 4\nSCALARS s float 1\n1 2 inf 4\n"), ":13:",
     "non-finite value in point array 's'"},
};

std::string be32(std::uint32_t v) {
  std::string s;
  for (int sh = 24; sh >= 0; sh -= 8) s += static_cast<char>(v >> sh);
  return s;
}
std::string bef(float v) { return be32(std::bit_cast<std::uint32_t>(v)); }

// A 4x3x3 PLOT3D grid (36 points), coordinates (i, j, k), rho = 1.
std::string p3d_header(std::int32_t ni, std::int32_t nj, std::int32_t nk) {
  return be32(static_cast<std::uint32_t>(ni)) + be32(static_cast<std::uint32_t>(nj)) + be32(static_cast<std::uint32_t>(nk));
}
std::string p3d_xyz() {
  std::string s = p3d_header(4, 3, 3);
  for (int a = 0; a < 3; ++a)
    for (int p = 0; p < 36; ++p) s += bef(float(a == 0 ? p % 4 : a == 1 ? (p / 4) % 3 : p / 12));
  return s;
}
std::string p3d_q(std::int32_t nk = 3, float rho = 1) {
  std::string s = p3d_header(4, 3, nk) + bef(0.5f) + bef(0) + bef(1e6f) + bef(0);
  for (int f = 0; f < 5; ++f)
    for (int p = 0; p < 4 * 3 * nk; ++p) s += bef(f == 0 ? rho : 0.25f * f);
  return s;
}

}  // namespace

TEST_CASE("malformed .off files are refused with file and line", "[readers][malformed]") {
  const auto dir = zs::test::scratch_dir("malformed-off");
  for (const TextCase& c : kOffCases) {
    const std::string path = (dir / c.file).string();
    write_bytes(path, c.content);
    require_refused([&] { read_off(path); }, path, c.where, c.what);
  }
}

TEST_CASE("malformed gzip is refused with file and byte offset", "[readers][malformed]") {
  const auto dir = zs::test::scratch_dir("malformed-gz");
  const std::string good = "4 1\n" + kVerts + "0 1 2 3\n";
  const std::string plain = (dir / "plain.off.gz").string();
  write_bytes(plain, good);
  require_refused([&] { read_off(plain); }, plain, " byte 0:", "not gzip");
  std::string packed = gzip_bytes(good + std::string(5000, '\n'));
  const std::string cut = (dir / "cut.off.gz").string();
  write_bytes(cut, packed.substr(0, packed.size() / 2));
  require_refused([&] { read_off(cut); }, cut, " byte ", "gzip");
  packed[packed.size() / 2] ^= 0x55;
  packed[packed.size() / 2 + 1] ^= 0x55;
  const std::string flipped = (dir / "flipped.vtk.gz").string();
  write_bytes(flipped, packed);
  require_refused([&] { read_vtk_legacy(flipped); }, flipped, " byte ", "gzip");
  // Content that is good gzip of a bad file: the line is of the decompressed text.
  const std::string inner = (dir / "inner.off.gz").string();
  write_bytes(inner, gzip_bytes("4 1\n" + kVerts + "0 1 2 7\n"));
  require_refused([&] { read_off(inner); }, inner, ":6:", "vertex index 7 out of range");
}

TEST_CASE("malformed VTK files are refused with file and line or byte", "[readers][malformed]") {
  const auto dir = zs::test::scratch_dir("malformed-vtk");
  for (const TextCase& c : kVtkCases) {
    const std::string path = (dir / c.file).string();
    write_bytes(path, c.content);
    require_refused([&] { read_vtk_legacy(path, c.file == "field.vtk" ? "rho" : ""); }, path, c.where, c.what);
  }
  const std::string head = "# vtk DataFile Version 3.0\nbad\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n";
  std::string points;
  for (int i = 0; i < 12; ++i) points += bef(i % 4 == 3 ? 1.0f : 0.0f);
  // Binary POINTS cut after 5 of 12 floats.
  const std::string cut = (dir / "binary_cut.vtk").string();
  write_bytes(cut, head + points.substr(0, 20));
  require_refused([&] { read_vtk_legacy(cut); }, cut, " byte " + std::to_string(head.size()) + ":",
                  "POINTS: 12 float values need 48 bytes, but only 20 remain");
  // A NaN as the 8th float: its own offset.
  std::string with_nan = points;
  with_nan.replace(28, 4, bef(std::numeric_limits<float>::quiet_NaN()));
  const std::string nan = (dir / "binary_nan.vtk").string();
  write_bytes(nan, head + with_nan + "\nCELLS 1 5\n" + be32(4) + be32(0) + be32(1) + be32(2) + be32(3));
  require_refused([&] { read_vtk_legacy(nan); }, nan, " byte " + std::to_string(head.size() + 28) + ":",
                  "non-finite coordinate of point 2");
  // Binary CELLS cut short.
  const std::string cells_cut = (dir / "binary_cells_cut.vtk").string();
  const std::string cells_head = head + points + "\nCELLS 1 5\n";
  write_bytes(cells_cut, cells_head + be32(4) + be32(0));
  require_refused([&] { read_vtk_legacy(cells_cut); }, cells_cut, " byte " + std::to_string(cells_head.size()) + ":",
                  "CELLS: 5 int values need 20 bytes");
  // A binary index out of range: the offset of that id.
  const std::string bad_id = (dir / "binary_index.vtk").string();
  write_bytes(bad_id, cells_head + be32(4) + be32(0) + be32(1) + be32(2) + be32(99) + "\n");
  require_refused([&] { read_vtk_legacy(bad_id); }, bad_id, " byte " + std::to_string(cells_head.size() + 16) + ":",
                  "point index 99 out of range");
}

TEST_CASE("malformed PLOT3D files are refused with file and byte offset", "[readers][malformed]") {
  const auto dir = zs::test::scratch_dir("malformed-p3d");
  const std::string good_xyz = (dir / "good.xyz").string(), good_q = (dir / "good.q").string();
  write_bytes(good_xyz, p3d_xyz());
  write_bytes(good_q, p3d_q());
  REQUIRE(read_plot3d(good_xyz, good_q, "density").cell_count() == 5 * 3 * 2 * 2);

  struct Case {
    std::string file, bytes;
    bool is_q;
    std::string where, what, field = "density";
  };
  std::string nan_xyz = p3d_xyz();
  nan_xyz.replace(12 + 4 * 36 + 4 * 5, 4, bef(std::numeric_limits<float>::infinity()));
  const std::vector<Case> cases{
      {"truncated.xyz", p3d_xyz().substr(0, 300), false, " byte 300:", "a 4x3x3 grid needs 444 bytes"},
      {"header_only.xyz", p3d_xyz().substr(0, 8), false, " byte 8:", "inside the 12-byte ni nj nk header"},
      {"negative.xyz", p3d_header(4, -3, 3) + p3d_xyz().substr(12), false, " byte 4:", "nj = -3 is not positive"},
      {"zero.xyz", p3d_header(4, 3, 0), false, " byte 8:", "nk = 0 is not positive"},
      {"huge.xyz", p3d_header(100000, 100000, 100000) + p3d_xyz().substr(12), false, " byte 0:", "absurd grid"},
      {"large.xyz", p3d_header(1000, 1000, 1000) + p3d_xyz().substr(12), false, " byte 444:",
       "a 1000x1000x1000 grid needs 12000000012 bytes"},
      {"flat.xyz", p3d_header(4, 3, 1) + p3d_xyz().substr(12, 144), false, " byte 0:", "has no hexahedra"},
      {"inf.xyz", nan_xyz, false, " byte " + std::to_string(12 + 4 * 36 + 4 * 5) + ":", "non-finite coordinate of point 5"},
      {"dims.q", p3d_q(4), true, " byte 0:", "q dims 4x3x4 differ from the xyz file's 4x3x3"},
      {"truncated.q", p3d_q().substr(0, 500), true, " byte 500:", "a 4x3x3 grid needs 748 bytes"},
      {"little_endian.q", std::string("\x04\0\0\0\x03\0\0\0\x03\0\0\0", 12), true, " byte 0:", "absurd grid"},
      {"zero_rho.q", p3d_q(3, 0.0f), true, " byte 28:", "density 0 at point 0: velocity-magnitude is undefined",
       "velocity-magnitude"},
  };
  for (const Case& c : cases) {
    const std::string path = (dir / c.file).string();
    write_bytes(path, c.bytes);
    const std::string xyz = c.is_q ? good_xyz : path, q = c.is_q ? path : good_q;
    require_refused([&] { read_plot3d(xyz, q, c.field); }, path, c.where, c.what);
  }
}
