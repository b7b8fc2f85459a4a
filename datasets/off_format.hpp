// The ZSWEEP/HAVS ".off" tetrahedral format: "nverts ntets", then "x y z s" lines, then lines
// of 4 zero-based vertex indices (8 for a hexahedron). Plain or gzip'd.
#pragma once

#include <string>
#include <string_view>

#include "zsweep/mesh/tet_mesh.hpp"

namespace zs {

// Reads path (gunzipped transparently). The header counts may share a line or take one each;
// blank lines and lines starting with '#' are skipped. A cell line of 8 indices is a
// hexahedron in VTK corner order (bottom face 0-3, top face 4-7 above it), split into 5 or 6
// tets by split_hexahedron's smallest-id-diagonal rule, so hexes sharing a face stay
// conforming. Every problem throws InputError "path:line: ..."; the mesh must pass check_mesh.
TetMesh read_off(const std::string& path);

// The same, from text already in memory; `name` is used in messages.
TetMesh parse_off(std::string_view text, const std::string& name);

// Writes "nverts ntets" and the records, numbers in their shortest exactly-round-tripping form
// (lossless like %.17g, but 0.2 stays "0.2"). Gzip'd when path ends in ".gz". Atomic.
void write_off(const std::string& path, const TetMesh& mesh);

// The text write_off produces, before any compression.
std::string format_off(const TetMesh& mesh);

}  // namespace zs
