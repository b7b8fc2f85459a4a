// VTK legacy UNSTRUCTURED_GRID files (ASCII or big-endian BINARY) read into a TetMesh, with
// volume cells split into conforming tets; and a writer for tet meshes in the same format.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "zsweep/mesh/tet_mesh.hpp"

namespace zs {

struct VtkReadResult {
  TetMesh mesh;
  std::string scalar_name;            // the point array that became mesh.scalars
  std::size_t skipped_cells = 0;      // cells that are not volumes (triangles, vertices, ...)
  std::size_t collapsed_cells = 0;    // cells repeating a corner id: only their non-flat tets kept
  std::vector<std::string> warnings;  // one line per kind of thing skipped or dropped
};

// Sections understood: POINTS; CELLS in the classic layout (count then ids per cell) or the
// 5.1 OFFSETS/CONNECTIVITY layout; CELL_TYPES; POINT_DATA/CELL_DATA with SCALARS, VECTORS,
// NORMALS, TEXTURE_COORDINATES, TENSORS, COLOR_SCALARS, LOOKUP_TABLE, GLOBAL_IDS,
// PEDIGREE_IDS, FIELD and METADATA (all but the chosen point array are skipped).
//
// Cells: tetra (10) kept as is; voxel (11), hexahedron (12), wedge (13), pyramid (14) split by
// cell_split.hpp's smallest-global-id diagonal rule, so neighbours stay conforming; any other
// type is skipped and counted in the warnings. A file yielding no tets is an error.
//
// The scalar: the point array named `field` (any array kind, FIELD arrays included); else the
// first 1-component point array; else the first 3-component one. A 3-component array gives
// its magnitude. No usable point array is an error ("no point scalars"), never a silent 0.
//
// Errors are InputError "path:LINE: ..." for text, "path: byte N: ..." inside binary blocks
// (offsets count decompressed bytes for a .vtk.gz).
VtkReadResult read_vtk_legacy_result(const std::string& path, const std::string& field = "");
VtkReadResult parse_vtk_legacy(std::string_view bytes, const std::string& name, const std::string& field = "");
TetMesh read_vtk_legacy(const std::string& path, const std::string& field = "");

// Writes the tets (type 10) and the point array "scalar", coordinates and scalars as double so
// that reading back is exact. Refuses a ".gz" path rather than write uncompressed bytes there.
void write_vtk_legacy(const std::string& path, const TetMesh& mesh, bool binary);
std::string format_vtk_legacy(const TetMesh& mesh, bool binary);

}  // namespace zs
