// FaceOctree: the tiled sweep's view-independent culling structure — an octree over the
// vertices whose leaves tile the mesh box, each leaf listing every face whose box meets it.
#pragma once

#include <cstdint>
#include <vector>

#include "zsweep/core/csr.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/raster/camera.hpp"
#include "zsweep/raster/face_raster.hpp"

namespace zs {

struct FaceOctree {
  std::vector<Bounds> leaf_box;  // leaves partition the mesh's bounding box (empty ones too)
  Csr leaf_faces;                // faces whose bounding box meets each leaf (closed test)
  int depth = 0;

  std::size_t leaf_count() const { return leaf_box.size(); }
  std::size_t bytes() const { return leaf_box.size() * sizeof(Bounds) + leaf_faces.bytes(); }
};

// Splits a node while it holds more than `leaf_vertices` vertices (up to max_depth levels).
FaceOctree build_face_octree(const TetMesh& mesh, const MeshTopology& topo, int leaf_vertices = 128,
                             int max_depth = 12);

// Per frame: each leaf's screen rectangle of pixel centres its projection can cover.
std::vector<PixelRect> project_leaves(const FaceOctree& tree, const Camera& camera);

}  // namespace zs
