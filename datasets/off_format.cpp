// The ZSWEEP/HAVS ".off" tetrahedral format: "nverts ntets", then "x y z s" lines, then lines
// of 4 zero-based vertex indices (8 for a hexahedron). Plain or gzip'd.
#include "datasets/off_format.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>

#include <zlib.h>

#include "datasets/cell_split.hpp"
#include "datasets/file_bytes.hpp"
#include "datasets/input_error.hpp"
#include "datasets/mesh_file.hpp"
#include "datasets/text_scanner.hpp"

namespace zs {
namespace {

// Counts above this cannot be meant (VertexId is 32-bit) and usually signal a corrupt header.
constexpr std::int64_t kMaxCount = std::int64_t{1} << 31;
// The shortest records: "0 0 0 0\n" and "0 1 2 3\n".
constexpr std::uint64_t kMinRecordBytes = 8;

std::size_t read_count(TextScanner& s, const char* expected, const char* noun) {
  const std::int64_t v = s.int_in_line(expected);
  if (v < 0) s.fail("negative " + std::string(noun) + " " + std::to_string(v));
  if (v > kMaxCount) s.fail("absurd " + std::string(noun) + " " + std::to_string(v) + " (more than 2^31)");
  return static_cast<std::size_t>(v);
}

double finite_value(TextScanner& s, const char* expected) {
  const double v = s.double_in_line(expected);
  if (!std::isfinite(v)) s.fail("non-finite " + std::string(expected) + " in " + s.record_name());
  return v;
}

VertexId read_index(TextScanner& s, std::size_t nverts) {
  const std::int64_t v = s.int_in_line("a vertex index");
  if (v < 0) s.fail("negative vertex index " + std::to_string(v) + " in " + s.record_name());
  if (static_cast<std::uint64_t>(v) >= nverts)
    s.fail("vertex index " + std::to_string(v) + " out of range (" + std::to_string(nverts) + " vertices) in " +
           s.record_name());
  return static_cast<VertexId>(v);
}

void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_number(std::string& out, std::uint64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

std::string gzip(const std::string& path, const std::string& plain) {
  z_stream z{};
  if (deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    fail_file(path, "zlib deflateInit2 failed");
  std::string out(deflateBound(&z, static_cast<uLong>(plain.size())), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(plain.data()));
  std::size_t in_left = plain.size(), produced = 0;
  int rc = Z_OK;
  // zlib counts in uInt, so feed inputs beyond 4 GiB in slices.
  constexpr std::size_t kSlice = 1u << 30;
  while (rc != Z_STREAM_END) {
    const std::size_t slice = std::min(in_left, kSlice);
    z.avail_in = static_cast<uInt>(slice);
    if (out.size() - produced < (1u << 16)) out.resize(out.size() * 2);
    const std::size_t room = std::min(out.size() - produced, kSlice);
    z.next_out = reinterpret_cast<Bytef*>(out.data() + produced);
    z.avail_out = static_cast<uInt>(room);
    rc = deflate(&z, slice == in_left ? Z_FINISH : Z_NO_FLUSH);
    in_left -= slice - z.avail_in;
    produced += room - z.avail_out;
    if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR) {
      deflateEnd(&z);
      fail_file(path, "zlib deflate failed");
    }
  }
  deflateEnd(&z);
  out.resize(produced);
  return out;
}

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

TetMesh parse_off(std::string_view text, const std::string& name) {
  TextScanner s(text, name, /*hash_comments=*/true);
  s.set_record("header");
  if (!s.next_line()) s.fail("empty file: expected the header \"nverts ntets\"");
  const std::size_t header_line = s.line();
  const std::size_t nverts = read_count(s, "a vertex count", "vertex count");
  if (!s.more_on_line()) s.begin_record();  // ZSWEEP also writes the counts on two lines
  const std::size_t ntets = read_count(s, "a tet count", "tet count");
  s.end_record();

  // Refuse before allocating: a corrupt or hostile header must not reserve gigabytes.
  const std::uint64_t records = std::uint64_t{nverts} + ntets;
  const std::uint64_t need = records == 0 ? 0 : records * kMinRecordBytes - 1;  // last newline optional
  if (need > s.remaining())
    fail_at_line(name, header_line,
                 "header promises " + std::to_string(nverts) + " vertices and " + std::to_string(ntets) +
                     " tets, which need at least " + std::to_string(need) + " bytes, but only " +
                     std::to_string(s.remaining()) + " remain");

  TetMesh mesh;
  mesh.points.resize(nverts);
  mesh.scalars.resize(nverts);
  for (std::size_t i = 0; i < nverts; ++i) {
    s.set_record("vertex", i, nverts);
    s.begin_record();
    Vec3& p = mesh.points[i];
    p.x = finite_value(s, "x coordinate");
    p.y = finite_value(s, "y coordinate");
    p.z = finite_value(s, "z coordinate");
    mesh.scalars[i] = finite_value(s, "scalar");
    s.end_record();
  }

  mesh.tets.reserve(ntets);
  for (std::size_t c = 0; c < ntets; ++c) {
    s.set_record("tet", c, ntets);
    s.begin_record();
    std::array<VertexId, 8> v{};
    for (int k = 0; k < 4; ++k) v[k] = read_index(s, nverts);
    if (s.more_on_line()) {
      s.set_record("hexahedron", c, ntets);
      for (int k = 4; k < 8; ++k) v[k] = read_index(s, nverts);
      s.end_record();
      // A fully collapsed hexahedron would give no tets; tolerated like any flat cell.
      split_hexahedron(std::span<const VertexId, 8>(v), mesh.tets);
      continue;
    }
    s.end_record();
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < a; ++b)
        if (v[a] == v[b]) s.fail("tet repeats vertex " + std::to_string(v[a]) + " in " + s.record_name());
    mesh.tets.push_back({v[0], v[1], v[2], v[3]});
  }
  s.set_record("the last tet");
  s.expect_end();

  const MeshCheck check = check_mesh(mesh);
  if (!check.ok()) throw InputError(name + ": " + check.error);
  return mesh;
}

TetMesh read_off(const std::string& path) { return parse_off(read_mesh_bytes(path), path); }

std::string format_off(const TetMesh& mesh) {
  std::string out;
  out.reserve(mesh.points.size() * 80 + mesh.tets.size() * 32 + 32);
  append_number(out, std::uint64_t{mesh.points.size()});
  out += ' ';
  append_number(out, std::uint64_t{mesh.tets.size()});
  out += '\n';
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    const Vec3& p = mesh.points[i];
    append_number(out, p.x);
    out += ' ';
    append_number(out, p.y);
    out += ' ';
    append_number(out, p.z);
    out += ' ';
    append_number(out, i < mesh.scalars.size() ? mesh.scalars[i] : 0.0);
    out += '\n';
  }
  for (const Tet& t : mesh.tets) {
    for (int k = 0; k < 4; ++k) {
      append_number(out, std::uint64_t{t[k]});
      out += k == 3 ? '\n' : ' ';
    }
  }
  return out;
}

void write_off(const std::string& path, const TetMesh& mesh) {
  std::string text = format_off(mesh);
  write_file_atomically(path, ends_with(path, ".gz") ? gzip(path, text) : text);
}

}  // namespace zs
