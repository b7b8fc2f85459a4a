// TileSweeper: the per-worker state of one sweep over one screen rectangle — the pixel lists,
// the per-pixel accumulators, projection of faces into the lists, and compositing up to a depth.
#pragma once

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "zsweep/image/image.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/optics/optical_model.hpp"
#include "zsweep/optics/segment_batch.hpp"
#include "zsweep/policy/list_allocator.hpp"
#include "zsweep/raster/camera.hpp"
#include "zsweep/raster/face_raster.hpp"
#include "zsweep/sweep/pixel_entry.hpp"
#include "zsweep/sweep/sweep_counts.hpp"

namespace zs {

template <bool Orthographic, class Blocks, class Integrator>
class TileSweeper {
 public:
  // Early ray termination: a pixel whose transmittance has fallen to `opaque_below` or less
  // takes no more entries and integrates nothing more (0: never; a pixel whose transmittance
  // reaches exactly 0 then still takes entries, which composite to nothing).
  // `face_cells`: the two cells of each face (MeshTopology::face_cells), to order coincident faces.
  TileSweeper(Blocks& blocks, const Integrator& integrator, const Camera& camera,
              const std::array<CellId, 2>* face_cells, float opaque_below = 0)
      : blocks_(blocks),
        integrator_(integrator),
        camera_(camera),
        face_cells_(face_cells),
        opaque_below_(opaque_below) {}

  void begin(const PixelRect& rect) {
    rect_ = rect;
    const std::size_t n = static_cast<std::size_t>(rect.area());
    list_.assign(n, PixelList{});
    light_.assign(n * 4, 0.0f);
    for (std::size_t i = 0; i < n; ++i) light_[i * 4 + 3] = 1.0f;  // transmittance
    inside_.assign(n, 0);
    last_tag_.assign(n, kNoTag);
    queued_.resize(n);  // a pixel is queued at most once at a time
    queued_count_ = 0;
    counts_ = {};
    list_bytes_ = 0;
#ifdef ZS_COUNT_INVARIANTS
    front_ = -std::numeric_limits<float>::infinity();
#endif
  }

  // `near` is the depth of the face's nearest vertex. Plane extrapolation at a snapped pixel
  // centre can fall slightly nearer; clamping keeps every entry behind the sweep front, so
  // no compositing pass can already have passed it, whatever the tiling. `far`: the face's exact
  // edges where it is tagged kFarFace.
  void project(const FaceSetup& face, float near, const FarFaceEdges& far) {
    // With termination off an insert need not read the pixel's light at all.
    if (opaque_below_ > 0) project_face<true>(face, near, far);
    else project_face<false>(face, near, far);
  }

  // Composites every segment whose back entry lies strictly nearer than `depth`: no face
  // still unprojected can put an entry there.
  void composite_before(float depth) {
    ++counts_.composite_passes;
#ifdef ZS_COUNT_INVARIANTS
    front_ = depth;
#endif
    // Lists only grow between passes, so every peak is reached just before one.
    peak_live_ = std::max(peak_live_, counts_.entries_inserted - counts_.entries_composited);
    peak_bytes_ = std::max(peak_bytes_, list_bytes_);
    // Entries nearer than this are final and so is any near-tied cluster among them: no face
    // still unprojected can land within a tie of them.
    const float final_below = std::isinf(depth) ? depth : depth - kTieTolerance * std::fabs(depth);
    std::uint32_t peak = counts_.peak_list_length;
    std::size_t keep = 0;
    for (std::size_t i = 0; i < queued_count_; ++i) {
      const std::uint32_t p = queued_[i];
      peak = std::max(peak, list_[p].length);
      composite_pixel(p, final_below);
      if (list_[p].length >= 2) queued_[keep++] = p;
    }
    counts_.peak_list_length = peak;
    queued_count_ = keep;
    flush_segments();  // before any insert reads a pixel's transmittance
  }

  // The most entries alive at once in any tile this sweeper swept, and the most bytes of
  // list blocks held at once (blocks only grow until the tile ends).
  std::uint64_t peak_live_entries() const { return peak_live_; }
  std::uint64_t peak_list_bytes() const { return peak_bytes_; }

  // Composites everything left and writes the rectangle's pixels into `image`.
  void finish(Image& image) {
    composite_before(std::numeric_limits<float>::infinity());
    // A pixel's last entry stays until here, and a pixel that never held two is never queued.
    if (counts_.entries_inserted > 0) counts_.peak_list_length = std::max(counts_.peak_list_length, 1u);
    const int w = rect_.width();
    for (int y = rect_.y0; y < rect_.y1; ++y)
      for (int x = rect_.x0; x < rect_.x1; ++x) {
        const std::size_t p = static_cast<std::size_t>(y - rect_.y0) * w + (x - rect_.x0);
        const PixelList& list = list_[p];
        counts_.entries_composited += list.length;  // the final exit: nothing behind it
        if (list.block) blocks_.release(list.block, list.capacity);  // begin() resets the lists
        store_pixel(image.pixel(x, y), &light_[p * 4]);
      }
#if defined(__SSE2__)
    _mm_sfence();  // the streamed pixels are visible before the tile is reported done
#endif
    blocks_.end_tile();
  }

  SweepCounts& counts() { return counts_; }

 private:
  // A pixel's list: its block (nearest first) and how much of it is in use, side by side
  // because an insert reads all three.
  struct PixelList {
    PixelEntry* block = nullptr;
    std::uint32_t length = 0;
    std::uint32_t capacity = 0;  // entries the block holds (0: no block)
  };

  template <bool Terminates>
  void project_face(const FaceSetup& face, float near, const FarFaceEdges& far) {
    ++counts_.faces_projected;
    const std::uint32_t tag = face.tag;
    const FacePlanes<Orthographic> planes(face);
    // The arrays' bases in registers for the face: the entries' stores may alias the vectors'
    // members, which would otherwise be reloaded every pixel.
    PixelList* const lists = list_.data();
    const float* const light = light_.data();
    rasterize_face_spans(
        face, rect_,
        [&](int y, int x0, int x1) __attribute__((always_inline)) {
          const FaceRow<Orthographic> row = planes.row(y);
          std::size_t p = static_cast<std::size_t>(y - rect_.y0) * rect_.width() + (x0 - rect_.x0);
          counts_.entries_inserted += static_cast<std::uint64_t>(x1 - x0);  // less any terminated
          for (int x = x0; x < x1; ++x, ++p) {
            FaceSample fs = row.at(x);
            if (!(fs.depth >= near)) [[unlikely]] {
              fs.depth = near;
              ++counts_.entries_clamped;
            }
            insert<Terminates>(lists, light, p, fs, tag);
          }
        },
        far);
  }

  template <bool Terminates>
  [[gnu::always_inline]] void insert(PixelList* lists, const float* light, std::size_t p, const FaceSample& fs,
                                     std::uint32_t tag) {
    // Everything behind a terminated pixel's composited part would be discarded anyway.
    if (Terminates && light[p * 4 + 3] <= opaque_below_) [[unlikely]] {
      ++counts_.entries_terminated;
      --counts_.entries_inserted;
      return;
    }
#ifdef ZS_COUNT_INVARIANTS
    assert(!(fs.depth < front_) && "an entry landed before the last compositing front");
#endif
    PixelList& list = lists[p];
    const std::uint32_t n = list.length;
    if (n == list.capacity) [[unlikely]] grow(list);
    PixelEntry* e = list.block;
    std::uint32_t at = n;
    if (n > 0 && entry_before(fs.depth, tag, e[n - 1].depth, e[n - 1].tag)) [[unlikely]] {
      do {
        e[at] = e[at - 1];
        --at;
      } while (at > 0 && entry_before(fs.depth, tag, e[at - 1].depth, e[at - 1].tag));
    }
    e[at] = {fs.depth, fs.scalar, tag};
    list.length = n + 1;
    // A pixel is queued from its second entry on; compositing dequeues it below two, so the
    // step to two is the only one that can find it unqueued.
    if (n + 1 == 2) {
      assert(queued_count_ < queued_.size());
      queued_[queued_count_++] = static_cast<std::uint32_t>(p);
    }
  }

  // (r, g, b, 1 − T) of one pixel into the frame's image, streamed past the caches where SSE is
  // there. Nothing reads the image during the sweep, so a cached write only fetches the line
  // first; and a tile's rows end where the next tile's begin, whose lines the other worker is
  // writing at the same time. The image's floats come from operator new or aligned_alloc
  // (BigVector), so every pixel is 16-byte aligned, as a streaming store needs.
  static void store_pixel(float* out, const float* light) {
    assert((reinterpret_cast<std::uintptr_t>(out) & 15) == 0);
#if defined(__SSE2__)
    const __m128 v = _mm_loadu_ps(light);
    const __m128 alpha = _mm_sub_ps(_mm_set1_ps(1.0f), v);
    const __m128 rgb = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
    _mm_stream_ps(out, _mm_or_ps(_mm_and_ps(rgb, v), _mm_andnot_ps(rgb, alpha)));
#else
    out[0] = light[0];
    out[1] = light[1];
    out[2] = light[2];
    out[3] = 1.0f - light[3];
#endif
  }

  // A full block is replaced by one twice its size.
  [[gnu::noinline]] void grow(PixelList& list) {
    const std::uint32_t old = list.capacity, capacity = old ? 2 * old : kFirstBlock;
    PixelEntry* block = blocks_.allocate(capacity);
    if (old) {
      std::copy_n(list.block, list.length, block);
      blocks_.release(list.block, old);
    }
    list.block = block;
    list.capacity = capacity;
    list_bytes_ += std::uint64_t(capacity - old) * sizeof(PixelEntry);
  }

  void composite_pixel(std::size_t p, float final_below) {
    const std::uint32_t n = list_[p].length;
    PixelEntry* e = list_[p].block;
    if (n < 2) return;
    if (last_tag_[p] == kNoTag && near_tie(e[0].depth, e[1].depth)) [[unlikely]] {
      if (!order_cluster(p, kAtHead, final_below)) return;
    }
    const float* light = &light_[p * 4];
    double length_scale = 1.0;
    if constexpr (!Orthographic) {
      const int x = rect_.x0 + static_cast<int>(p % rect_.width());
      const int y = rect_.y0 + static_cast<int>(p / rect_.width());
      length_scale = camera_.length_per_depth(x + 0.5, y + 0.5);
    }
    // The pixel's state in registers for the walk; order_cluster reads it from the arrays.
    int inside = inside_[p];
    std::uint32_t last_tag = last_tag_[p], i = 0;
    // The batch's size in a register: the batch's stores may alias it.
    int queued = segments_.size;
    bool live = light[3] > opaque_below_;  // changes only when a flush composites
    for (; i + 1 < n; ++i) {
      if (!(e[i + 1].depth < final_below)) break;
      if (i + 2 < n && near_tie(e[i + 1].depth, e[i + 2].depth)) [[unlikely]] {
        inside_[p] = static_cast<std::int16_t>(inside);
        last_tag_[p] = last_tag;
        if (!order_cluster(p, i, final_below)) break;
      }
      const PixelEntry& node = e[i];
      const PixelEntry& back = e[i + 1];
      const std::uint32_t tag = node.tag;
      inside += int((tag & kBoundaryEnter) != 0) - int((tag & kBoundaryExit) != 0);
      if (inside > 0 && live) {
        const double len = std::max(0.0, double(back.depth) - double(node.depth)) * length_scale;
        segments_.put(queued++, static_cast<std::uint32_t>(p), node.scalar, back.scalar, len);
        if (queued == SegmentBatch::kCapacity) {
          segments_.size = queued;
          flush_segments();
          queued = 0;
          live = light[3] > opaque_below_;
        }
      }
      last_tag = tag;
    }
    segments_.size = queued;
    inside_[p] = static_cast<std::int16_t>(inside);
    last_tag_[p] = last_tag;
    // What is left (a few entries) moves to the front of the block.
    if (i > 0) std::copy(e + i, e + n, e);
    list_[p].length = n - i;
    counts_.entries_composited += i;
  }

  // Integrates the queued segments and composites each onto its pixel, in queue order (each
  // ray's own segments are queued front to back). A pixel that turned opaque since its
  // segment was queued takes nothing more, as if the segment had not been queued.
  void flush_segments() {
    integrate_batch(integrator_, segments_);
    // Size, count and pixel base in locals: the vector stores may alias anything, and would
    // otherwise reload them every segment.
    const int size = segments_.size;
    float* const light = light_.data();
    const float opaque_below = opaque_below_;
    std::uint64_t integrated = 0;
    // A ray's segments are queued one after another: its pixel stays in a register for the
    // run, instead of every segment waiting on the store of the one before.
    for (int i = 0; i < size;) {
      const std::uint32_t ray = segments_.ray[i];
      float* const pixel = light + std::size_t(ray) * 4;
      PixelLight acc = PixelLight::load(pixel);
      do {
        integrated += acc.take(segments_.light[i], opaque_below);
      } while (++i < size && segments_.ray[i] == ray);
      acc.store(pixel);
    }
    counts_.segments_integrated += integrated;
    segments_.size = 0;
  }

  // One pixel's (r, g, b, T) while segments are composited onto it: C += T·L_seg, T *= T_seg
  // in float, one vector operation each where SSE is there; take() does nothing (false) once
  // the pixel is opaque.
  struct PixelLight {
#if defined(__SSE2__)
    __m128 v;
    static PixelLight load(const float* p) { return {_mm_loadu_ps(p)}; }
    void store(float* p) const { _mm_storeu_ps(p, v); }
    bool take(const float* segment, float opaque_below) {
      const __m128 t = _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 3, 3, 3));
      if (!(_mm_cvtss_f32(t) > opaque_below)) return false;
      const __m128 seen = _mm_mul_ps(t, _mm_loadu_ps(segment));
      // Lane 3 becomes 0 + T·T_seg = T·T_seg exactly (T·T_seg ≥ 0).
      const __m128 rgb = _mm_and_ps(v, _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1)));
      v = _mm_add_ps(rgb, seen);
      return true;
    }
#else
    float v[4];
    static PixelLight load(const float* p) { return {{p[0], p[1], p[2], p[3]}}; }
    void store(float* p) const { std::copy(v, v + 4, p); }
    bool take(const float* segment, float opaque_below) {
      const float t = v[3];
      if (!(t > opaque_below)) return false;
      for (int c = 0; c < 3; ++c) v[c] += t * segment[c];
      v[3] = t * segment[3];
      return true;
    }
#endif
  };

  // Near-tied entries (coincident faces of different cells: a zero-volume cell, a seam, a
  // sliver thinner than float resolves, a pair that snapping inverted) reach the list in the
  // order rounding gives them, but a segment must lie inside one cell. Among the cluster of
  // near-tied entries after entry `at` (kAtHead: at the head, where the ray comes from outside
  // the mesh), the one that leaves the cell the ray is in goes first, moved to just after
  // `at`. Decided only when the cluster is complete (all of it below `final_below`), so the
  // order does not depend on when a compositing pass comes: returns false until then.
  bool order_cluster(std::size_t p, std::uint32_t at, float final_below) {
    PixelEntry* e = list_[p].block;
    const std::uint32_t n = list_[p].length, first = at == kAtHead ? 0 : at + 1;
    std::uint32_t end = first;
    while (end < n && near_tie(e[first].depth, e[end].depth)) {
      if (!(e[end].depth < final_below)) return false;
      ++end;
    }
    const CellId cell = at == kAtHead ? kNoCell : cell_after(p, e[at]);
    if (cell == kUnknownCell) return true;
    for (std::uint32_t k = first; k != end; ++k) {
      const std::array<CellId, 2>& c = face_cells_[e[k].tag & kFaceIdMask];
      if (c[0] != cell && c[1] != cell) continue;  // kNoCell: a boundary face
      if (k != first) {
        // Where rounding or snapping inverted the pair, the cell boundary is the nearer depth.
        e[k].depth = e[first].depth;
        std::rotate(e + first, e + k, e + k + 1);
      }
      return true;
    }
    return true;
  }

  // The cell (or uniform region) the ray is in just behind `node`: through a boundary face, the
  // crossing count says whether it is inside (a region is not convex, so leaving it and entering
  // it again are two boundary faces of one label); through an inner face, the one of node's
  // cells the previous entry did not share, or kUnknownCell where the chain of cells is broken.
  CellId cell_after(std::size_t p, const PixelEntry& node) const {
    const std::array<CellId, 2>& n = face_cells_[node.tag & kFaceIdMask];
    if (n[1] == kNoCell) {
      const int inside = inside_[p] + ((node.tag & kBoundaryEnter) ? 1 : 0) - ((node.tag & kBoundaryExit) ? 1 : 0);
      return inside > 0 ? n[0] : kNoCell;
    }
    if (last_tag_[p] != kNoTag) {
      const std::array<CellId, 2>& b = face_cells_[last_tag_[p] & kFaceIdMask];
      for (int i = 0; i < 2; ++i)
        if (n[i] == b[0] || n[i] == b[1]) return n[1 - i];
    }
    return kUnknownCell;
  }

  // ~700 float ulps: besides rounding, this covers pairs that sub-pixel snapping inverted
  // (a centre just outside a face's true triangle extrapolates its plane past a neighbour's
  // near their shared edge), measured up to 1.6e-5 relative on sub-pixel slivers.
  static constexpr float kTieTolerance = 4e-5f;
  static bool near_tie(float a, float b) { return std::fabs(a - b) <= kTieTolerance * std::fabs(a); }
  static constexpr std::uint32_t kNoTag = ~0u;
  static constexpr CellId kUnknownCell = kNoCell - 1;
  static constexpr std::uint32_t kAtHead = ~0u;

  Blocks& blocks_;
  const Integrator& integrator_;
  const Camera& camera_;
  const std::array<CellId, 2>* face_cells_;
  float opaque_below_;
  PixelRect rect_;
  std::vector<PixelList> list_;
  std::vector<float> light_;          // r, g, b, transmittance per pixel
  std::vector<std::int16_t> inside_;  // boundary crossings so far: > 0 means inside the mesh
  std::vector<std::uint32_t> last_tag_;  // tag of the last composited entry (kNoTag: none)
  std::vector<std::uint32_t> queued_;  // pixels holding ≥ 2 entries, in first-touch order
  std::size_t queued_count_ = 0;       // how many of queued_ are in use
  SegmentBatch segments_;                // final segments not yet integrated
  SweepCounts counts_;
  std::uint64_t peak_live_ = 0;
  std::uint64_t list_bytes_ = 0, peak_bytes_ = 0;
#ifdef ZS_COUNT_INVARIANTS
  float front_ = 0;  // depth of the last compositing pass: no entry may land before it
#endif
};

}  // namespace zs
