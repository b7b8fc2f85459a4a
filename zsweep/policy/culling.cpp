#include "zsweep/policy/culling.hpp"

#include <algorithm>

#include "zsweep/core/radix_sort.hpp"
#include "zsweep/raster/face_setup.hpp"
#include "zsweep/sweep/sweep_key.hpp"

namespace zs {

std::size_t CullingBuffers::bin_bytes() const {
  return bins.bytes();
}

std::size_t CullingBuffers::scratch_bytes() const {
  std::size_t b = bins.scratch_bytes();
  for (const auto& s : radix_scratch) b += s.value.capacity() * sizeof(std::uint64_t);
  for (const auto& s : face_stamp) b += s.value.capacity() * sizeof(std::uint32_t);
  return b;
}

BinCulling::BinCulling(CullingBuffers& buffers, const ViewSetup& view, const std::vector<PixelRect>& tiles, int width,
                       int height, int workers)
    : bins_(buffers.bins), scratch_(buffers.radix_scratch) {
  undrawn_ = bin_faces(view, tiles, width, height, buffers.bins);
  if (scratch_.size() < static_cast<std::size_t>(workers)) scratch_.resize(workers);
}

void BinCulling::collect(int worker, std::size_t tile, std::vector<std::uint64_t>& keys) {
  keys.clear();
  bins_.append_tile(tile, keys);
  radix_sort_by_high_word(keys, scratch_[worker].value);  // a bin lists its faces in id order
}

OctreeCulling::OctreeCulling(CullingBuffers& buffers, const FaceOctree& octree, const Camera& camera,
                             const ViewSetup& view, const std::vector<PixelRect>& tiles, int workers)
    : octree_(octree), view_(view), tiles_(tiles), leaf_rects_(project_leaves(octree, camera)),
      face_stamp_(buffers.face_stamp) {
  if (face_stamp_.size() < static_cast<std::size_t>(workers)) face_stamp_.resize(workers);
  // Stamps are tile indices, which repeat from frame to frame: every one is reset.
  for (int w = 0; w < workers; ++w) face_stamp_[w].value.assign(view.face_count, ~0u);
}

void OctreeCulling::collect(int worker, std::size_t t, std::vector<std::uint64_t>& keys) {
  // The leaves whose projection meets the tile's shaft, then each of their faces once, kept
  // when its own snapped bounds meet the tile.
  std::vector<std::uint32_t>& stamp = face_stamp_[worker].value;
  const PixelRect& tile = tiles_[t];
  keys.clear();
  for (std::size_t l = 0; l < leaf_rects_.size(); ++l) {
    const PixelRect& r = leaf_rects_[l];
    if (r.x1 <= tile.x0 || r.x0 >= tile.x1 || r.y1 <= tile.y0 || r.y0 >= tile.y1) continue;
    for (std::uint32_t f : octree_.leaf_faces.row(l)) {
      if (stamp[f] == t) continue;
      stamp[f] = static_cast<std::uint32_t>(t);
      const FaceBox box(view_, f);
      if (box.drawn && !face_pixel_bounds(box.X, box.Y, tile).empty()) keys.push_back(depth_key(box.near, f));
    }
  }
  std::sort(keys.begin(), keys.end());
}

}  // namespace zs
