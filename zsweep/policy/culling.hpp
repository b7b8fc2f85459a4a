// Culling policies: which faces a tile's sweep must project, as sweep keys in sweep order.
// `BinCulling` lists every face under the tiles its snapped bounds meet, once per frame;
// `OctreeCulling` queries the view-independent face octree with the tile's shaft on the worker
// that sweeps the tile, as the paper does.
#pragma once

#include <concepts>
#include <cstdint>
#include <vector>

#include "zsweep/core/own_line.hpp"
#include "zsweep/policy/culling_kind.hpp"
#include "zsweep/raster/camera.hpp"
#include "zsweep/raster/pixel_rect.hpp"
#include "zsweep/raster/view_setup.hpp"
#include "zsweep/sweep/face_bins.hpp"
#include "zsweep/sweep/face_octree.hpp"

namespace zs {

// The contract: built once per frame for the frame's tiles and workers; collect(worker, tile,
// keys) replaces `keys` with the depth_key of every face that may cover a pixel of the tile —
// at least every face that does — each once, sorted (sweep order). Called by worker `worker`
// only, concurrently with the other workers.
template <class C>
concept TileCulling = requires(C& c, int worker, std::size_t tile, std::vector<std::uint64_t>& keys) {
  { c.collect(worker, tile, keys) } -> std::same_as<void>;
};

// What the culling policies keep between frames when a Renderer owns them.
struct CullingBuffers {
  FaceBins bins;
  std::vector<OwnLine<std::vector<std::uint64_t>>> radix_scratch;  // per worker
  std::vector<OwnLine<std::vector<std::uint32_t>>> face_stamp;     // per worker (octree)
  std::size_t bin_bytes() const;      // the bins: sized by the view's faces and tiles
  std::size_t scratch_bytes() const;  // per-worker binning scratch, radix buffers and stamps
  std::size_t bytes() const { return bin_bytes() + scratch_bytes(); }
};

class BinCulling {
 public:
  // Bins into `buffers` (which must outlive the culling).
  BinCulling(CullingBuffers& buffers, const ViewSetup& view, const std::vector<PixelRect>& tiles, int width, int height,
             int workers);
  void collect(int worker, std::size_t tile, std::vector<std::uint64_t>& keys);
  std::size_t undrawn_faces() const { return undrawn_; }  // found while binning

 private:
  const FaceBins& bins_;
  std::size_t undrawn_ = 0;
  std::vector<OwnLine<std::vector<std::uint64_t>>>& scratch_;  // per worker: the radix sort's
};

class OctreeCulling {
 public:
  OctreeCulling(CullingBuffers& buffers, const FaceOctree& octree, const Camera& camera, const ViewSetup& view,
                const std::vector<PixelRect>& tiles, int workers);
  void collect(int worker, std::size_t tile, std::vector<std::uint64_t>& keys);

 private:
  const FaceOctree& octree_;
  const ViewSetup& view_;
  const std::vector<PixelRect>& tiles_;
  std::vector<PixelRect> leaf_rects_;
  // Per worker: the tile each face was last taken for, so a face listed by several of the
  // tile's leaves is taken once.
  std::vector<OwnLine<std::vector<std::uint32_t>>>& face_stamp_;
};

static_assert(TileCulling<BinCulling> && TileCulling<OctreeCulling>);

}  // namespace zs
