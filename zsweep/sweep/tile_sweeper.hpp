// TileSweeper: the per-worker state of one sweep over one screen rectangle — the pixel lists,
// the per-pixel accumulators, projection of faces into the lists, and compositing up to a depth.
#pragma once

#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "zsweep/image/image.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/optics/optical_model.hpp"
#include "zsweep/optics/segment_batch.hpp"
#include "zsweep/raster/camera.hpp"
#include "zsweep/raster/face_raster.hpp"
#include "zsweep/sweep/pixel_node.hpp"

namespace zs {

// Counts for one sweep, reported per tile and summed per frame.
struct SweepCounts {
  std::uint64_t faces_projected = 0;
  std::uint64_t vertices_swept = 0;
  std::uint64_t entries_inserted = 0;
  std::uint64_t entries_composited = 0;
  std::uint64_t entries_clamped = 0;  // plane said nearer than the face's nearest vertex
  std::uint64_t entries_terminated = 0;  // not inserted: the pixel was already opaque
  std::uint64_t segments_integrated = 0;
  std::uint64_t composite_passes = 0;
  std::uint32_t peak_list_length = 0;
};

template <bool Orthographic, class Nodes, class Integrator>
class TileSweeper {
 public:
  // Early ray termination: a pixel whose transmittance has fallen to `opaque_below` or less
  // takes no more entries and integrates nothing more (0: never).
  // `face_cells`: the two cells of each face (MeshTopology::face_cells), to order coincident faces.
  // `far_faces`: the frame's exact edges of faces beyond the guard band.
  TileSweeper(Nodes& nodes, const Integrator& integrator, const Camera& camera,
              const std::array<CellId, 2>* face_cells, const FarFaces& far_faces, float opaque_below = 0)
      : nodes_(nodes),
        integrator_(integrator),
        camera_(camera),
        face_cells_(face_cells),
        far_faces_(far_faces),
        opaque_below_(opaque_below) {}

  void begin(const PixelRect& rect) {
    rect_ = rect;
    const std::size_t n = static_cast<std::size_t>(rect.area());
    head_.assign(n, nullptr);
    tail_.assign(n, nullptr);
    light_.assign(n * 4, 0.0f);
    for (std::size_t i = 0; i < n; ++i) light_[i * 4 + 3] = 1.0f;  // transmittance
    inside_.assign(n, 0);
    last_tag_.assign(n, kNoTag);
    length_.assign(n, 0);
    touched_.clear();
    counts_ = {};
#ifdef ZS_COUNT_INVARIANTS
    front_ = -std::numeric_limits<float>::infinity();
#endif
  }

  // `near` is the depth of the face's nearest vertex. Plane extrapolation at a snapped pixel
  // centre can fall slightly nearer; clamping keeps every entry behind the sweep front, so
  // no compositing pass can already have passed it, whatever the tiling.
  void project(const FaceSetup& face, float near) {
    ++counts_.faces_projected;
    const std::uint32_t tag = face.tag;
    const FacePlanes<Orthographic> planes(face);
    rasterize_face_spans(
        face, rect_,
        [&](int y, int x0, int x1) {
          const FaceRow<Orthographic> row = planes.row(y);
          std::size_t p = static_cast<std::size_t>(y - rect_.y0) * rect_.width() + (x0 - rect_.x0);
          counts_.entries_inserted += static_cast<std::uint64_t>(x1 - x0);  // less any terminated
          for (int x = x0; x < x1; ++x, ++p) {
            FaceSample fs = row.at(x);
            if (!(fs.depth >= near)) [[unlikely]] {
              fs.depth = near;
              ++counts_.entries_clamped;
            }
            insert(p, fs, tag);
          }
        },
        &far_faces_);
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
    // Entries nearer than this are final and so is any near-tied cluster among them: no face
    // still unprojected can land within a tie of them.
    const float final_below = std::isinf(depth) ? depth : depth - kTieTolerance * std::fabs(depth);
    std::uint32_t peak = counts_.peak_list_length;
    std::size_t keep = 0;
    for (std::size_t i = 0; i < touched_.size(); ++i) {
      const std::uint32_t p = touched_[i];
      peak = std::max(peak, length_[p]);
      composite_pixel(p, final_below);
      if (length_[p] >= 2) touched_[keep++] = p;
    }
    counts_.peak_list_length = peak;
    touched_.resize(keep);
    flush_segments();  // before any insert reads a pixel's transmittance
  }

  // The most entries alive at once in any tile this sweeper swept.
  std::uint64_t peak_live_entries() const { return peak_live_; }

  // Composites everything left and writes the rectangle's pixels into `image`.
  void finish(Image& image) {
    composite_before(std::numeric_limits<float>::infinity());
    // A pixel's last entry stays until here, and a pixel that never held two is never queued.
    if (counts_.entries_inserted > 0) counts_.peak_list_length = std::max(counts_.peak_list_length, 1u);
    const int w = rect_.width();
    for (int y = rect_.y0; y < rect_.y1; ++y)
      for (int x = rect_.x0; x < rect_.x1; ++x) {
        const std::size_t p = static_cast<std::size_t>(y - rect_.y0) * w + (x - rect_.x0);
        if (PixelNode* last = head_[p]) {  // the final exit: nothing behind it
          ++counts_.entries_composited;
          nodes_.release(last);
          head_[p] = tail_[p] = nullptr;
          length_[p] = 0;
        }
        float* out = image.pixel(x, y);
        out[0] = light_[p * 4 + 0];
        out[1] = light_[p * 4 + 1];
        out[2] = light_[p * 4 + 2];
        out[3] = 1.0f - light_[p * 4 + 3];
      }
    nodes_.end_tile();
  }

  SweepCounts& counts() { return counts_; }

 private:
  void insert(std::size_t p, const FaceSample& fs, std::uint32_t tag) {
    // Everything behind a terminated pixel's composited part would be discarded anyway.
    if (light_[p * 4 + 3] <= opaque_below_) [[unlikely]] {
      ++counts_.entries_terminated;
      --counts_.entries_inserted;
      return;
    }
#ifdef ZS_COUNT_INVARIANTS
    assert(!(fs.depth < front_) && "an entry landed before the last compositing front");
#endif
    PixelNode* n = nodes_.allocate();
    n->depth = fs.depth;
    n->scalar = fs.scalar;
    n->tag = tag;
    PixelNode* after = tail_[p];
    if (after && !entry_before(fs.depth, tag, after->depth, after->tag)) [[likely]] {  // appended
      n->prev = after;
      n->next = nullptr;
      after->next = n;
      tail_[p] = n;
    } else {
      while (after && entry_before(fs.depth, tag, after->depth, after->tag)) after = after->prev;
      n->prev = after;
      n->next = after ? after->next : head_[p];
      (after ? after->next : head_[p]) = n;
      (n->next ? n->next->prev : tail_[p]) = n;
    }
    // A pixel is queued from its second entry on; compositing dequeues it below two, so the
    // step to two is the only one that can find it unqueued.
    if (++length_[p] == 2) touched_.push_back(static_cast<std::uint32_t>(p));
  }

  void composite_pixel(std::size_t p, float final_below) {
    PixelNode* node = head_[p];
    if (!node) return;
    if (last_tag_[p] == kNoTag && node->next && near_tie(node->depth, node->next->depth)) [[unlikely]] {
      node = next_in_cell(p, nullptr, final_below);
      if (!node) return;
    }
    const float* light = &light_[p * 4];
    double length_scale = 1.0;
    if constexpr (!Orthographic) {
      const int x = rect_.x0 + static_cast<int>(p % rect_.width());
      const int y = rect_.y0 + static_cast<int>(p / rect_.width());
      length_scale = camera_.length_per_depth(x + 0.5, y + 0.5);
    }
    // The pixel's state in registers for the walk; next_in_cell reads it from the arrays.
    int inside = inside_[p];
    std::uint32_t last_tag = last_tag_[p], composited = 0;
    while (PixelNode* back = node->next) {
      if (!(back->depth < final_below)) break;
      if (back->next && near_tie(back->depth, back->next->depth)) [[unlikely]] {
        inside_[p] = static_cast<std::int16_t>(inside);
        last_tag_[p] = last_tag;
        back = next_in_cell(p, node, final_below);
        if (!back) break;
      }
      const std::uint32_t tag = node->tag;
      inside += int((tag & kBoundaryEnter) != 0) - int((tag & kBoundaryExit) != 0);
      if (inside > 0 && light[3] > opaque_below_) {
        const double len = std::max(0.0, double(back->depth) - double(node->depth)) * length_scale;
        segments_.push(static_cast<std::uint32_t>(p), node->scalar, back->scalar, len);
        if (segments_.full()) flush_segments();
      }
      last_tag = tag;
      nodes_.release(node);
      ++composited;
      node = back;
    }
    inside_[p] = static_cast<std::int16_t>(inside);
    last_tag_[p] = last_tag;
    length_[p] -= composited;
    counts_.entries_composited += composited;
    node->prev = nullptr;
    head_[p] = node;
  }

  // Integrates the queued segments and composites each onto its pixel, in queue order (each
  // ray's own segments are queued front to back). A pixel that turned opaque since its
  // segment was queued takes nothing more, as if the segment had not been queued.
  void flush_segments() {
    integrate_batch(integrator_, segments_);
    for (int i = 0; i < segments_.size; ++i) {
      float* light = &light_[std::size_t(segments_.ray[i]) * 4];
      const float t = light[3];
      if (!(t > opaque_below_)) continue;
      light[0] += t * static_cast<float>(segments_.r[i]);
      light[1] += t * static_cast<float>(segments_.g[i]);
      light[2] += t * static_cast<float>(segments_.b[i]);
      light[3] = t * static_cast<float>(segments_.transmittance[i]);
      ++counts_.segments_integrated;
    }
    segments_.size = 0;
  }

  // Near-tied entries (coincident faces of different cells: a zero-volume cell, a seam, a
  // sliver thinner than float resolves, a pair that snapping inverted) reach the list in the
  // order rounding gives them, but a segment must lie inside one cell. Among the cluster of
  // near-tied entries after `node` (nullptr: at the head, where the ray comes from outside
  // the mesh), the one that leaves the cell the ray is in goes first. Decided only when the
  // cluster is complete (all of it below `final_below`), so the order does not depend on when
  // a compositing pass comes: returns nullptr until then.
  PixelNode* next_in_cell(std::size_t p, PixelNode* node, float final_below) {
    PixelNode* first = node ? node->next : head_[p];
    PixelNode* end = first;
    while (end && near_tie(first->depth, end->depth)) {
      if (!(end->depth < final_below)) return nullptr;
      end = end->next;
    }
    const CellId cell = node ? cell_after(p, node) : kNoCell;
    if (cell == kUnknownCell) return first;
    for (PixelNode* e = first; e != end; e = e->next) {
      const std::array<CellId, 2>& c = face_cells_[e->tag & kFaceIdMask];
      if (c[0] != cell && c[1] != cell) continue;  // kNoCell: a boundary face
      if (e != first) {
        // Where rounding or snapping inverted the pair, the cell boundary is the nearer depth.
        e->depth = first->depth;
        move_before(p, first, e);
      }
      return e;
    }
    return first;
  }

  // The cell the ray is in just behind `node`: the one of node's cells the previous entry
  // did not share (kNoCell: outside the mesh), or kUnknownCell where the chain of cells is
  // broken.
  CellId cell_after(std::size_t p, const PixelNode* node) const {
    const std::array<CellId, 2>& n = face_cells_[node->tag & kFaceIdMask];
    if (last_tag_[p] != kNoTag) {
      const std::array<CellId, 2>& b = face_cells_[last_tag_[p] & kFaceIdMask];
      for (int i = 0; i < 2; ++i)
        if (n[i] != kNoCell && (n[i] == b[0] || n[i] == b[1])) return n[1 - i];
    }
    if (n[1] != kNoCell) return kUnknownCell;
    // Entering or leaving through a boundary face: the crossing count says which.
    const int inside = inside_[p] + ((node->tag & kBoundaryEnter) ? 1 : 0) - ((node->tag & kBoundaryExit) ? 1 : 0);
    return inside > 0 ? n[0] : kNoCell;
  }

  // ~700 float ulps: besides rounding, this covers pairs that sub-pixel snapping inverted
  // (a centre just outside a face's true triangle extrapolates its plane past a neighbour's
  // near their shared edge), measured up to 1.6e-5 relative on sub-pixel slivers.
  static constexpr float kTieTolerance = 4e-5f;
  static bool near_tie(float a, float b) { return std::fabs(a - b) <= kTieTolerance * std::fabs(a); }
  // Moves e (further down the list) to just before `first`.
  void move_before(std::size_t p, PixelNode* first, PixelNode* e) {
    e->prev->next = e->next;
    (e->next ? e->next->prev : tail_[p]) = e->prev;
    e->prev = first->prev;
    e->next = first;
    (first->prev ? first->prev->next : head_[p]) = e;
    first->prev = e;
  }

  static constexpr std::uint32_t kNoTag = ~0u;
  static constexpr CellId kUnknownCell = kNoCell - 1;

  Nodes& nodes_;
  const Integrator& integrator_;
  const Camera& camera_;
  const std::array<CellId, 2>* face_cells_;
  const FarFaces& far_faces_;
  float opaque_below_;
  PixelRect rect_;
  std::vector<PixelNode*> head_, tail_;  // nearest and deepest entry of each pixel
  std::vector<float> light_;          // r, g, b, transmittance per pixel
  std::vector<std::int16_t> inside_;  // boundary crossings so far: > 0 means inside the mesh
  std::vector<std::uint32_t> last_tag_;  // tag of the last composited entry (kNoTag: none)
  std::vector<std::uint32_t> length_;
  std::vector<std::uint32_t> touched_;  // pixels holding ≥ 2 entries, in first-touch order
  SegmentBatch segments_;                // final segments not yet integrated
  SweepCounts counts_;
  std::uint64_t peak_live_ = 0;
#ifdef ZS_COUNT_INVARIANTS
  float front_ = 0;  // depth of the last compositing pass: no entry may land before it
#endif
};

}  // namespace zs
