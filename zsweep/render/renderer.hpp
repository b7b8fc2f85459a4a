// Renderer: the sweep renderer of one scene kept across frames. It owns what a frame would
// otherwise allocate and fault in afresh — the view set-up arrays, the culling's bins and
// stamps, each worker's keys and stamps — and what does not depend on the view (the
// transfer function's pieces, the empty space, the resolved optics), so a turntable's first
// frame pays for the memory and the later ones reuse it. Frames are bitwise those of
// render_frame, which is a Renderer used once.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/optics/tf_pieces.hpp"
#include "zsweep/raster/camera.hpp"
#include "zsweep/raster/view_setup.hpp"
#include "zsweep/render/empty_space.hpp"
#include "zsweep/render/frame.hpp"
#include "zsweep/render/render_options.hpp"
#include "zsweep/render/scene.hpp"
#include "zsweep/render/sweep_buffers.hpp"
#include "zsweep/sweep/face_octree.hpp"

namespace zs {

// Bytes a Renderer holds, by component (capacities: what its next frame reuses).
struct RendererMemory {
  std::size_t view_setup = 0;    // per vertex: screen position, scalar, target depth
  std::size_t setup_scratch = 0; // per cell: farthest vertex depth
  std::size_t empty_space = 0;   // the visible region's face cells
  std::size_t bins = 0;          // the bins and their cursors
  std::size_t culling_scratch = 0;  // per-worker binning scratch, radix buffers and octree stamps
  std::size_t workers = 0;       // per-worker keys and vertex stamps
  std::size_t total() const { return view_setup + setup_scratch + empty_space + bins + culling_scratch + workers; }
};

class Renderer {
 public:
  // The scene, topology and octree must outlive the renderer and not change while it lives.
  // `octree` is required for Culling::Octree.
  Renderer(const Scene& scene, const MeshTopology& topo, const FaceOctree* octree = nullptr);
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Frame render(const Camera& camera, const RenderOptions& options);
  // Renders into `frame`, reusing its image when the size matches.
  void render(const Camera& camera, const RenderOptions& options, Frame& frame);

  RendererMemory memory() const;
  std::size_t frames() const { return frames_; }

 private:
  const EmptySpace& empty_space(const RenderOptions& options, double& seconds);

  const Scene& scene_;
  const MeshTopology& topo_;
  const FaceOctree* octree_;
  TfPieces pieces_;
  std::optional<EmptySpace> empty_;  // found on the first frame that skips empty space
  const EmptySpace none_{};
  std::map<std::string, OpticsChoice> optics_;  // by requested spec name
  ViewSetup view_;
  ViewSetupScratch view_scratch_;
  SweepBuffers sweep_;
  std::size_t frames_ = 0;
};

}  // namespace zs
