// render_frame: one sweep render of a scene — view set-up, culling, the scheduled tile sweeps
// and the merged statistics. Policies are dispatched here once per frame, never inside loops.
#pragma once

#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/raster/camera.hpp"
#include "zsweep/render/frame.hpp"
#include "zsweep/render/render_options.hpp"
#include "zsweep/render/scene.hpp"
#include "zsweep/sweep/face_octree.hpp"

namespace zs {

// `octree` is the mesh's view-independent culling structure, required for Culling::Octree.
Frame render_frame(const Scene& scene, const MeshTopology& topo, const Camera& camera, const RenderOptions& options,
                   const FaceOctree* octree = nullptr);

}  // namespace zs
