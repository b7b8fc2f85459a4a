#include "zsweep/render/renderer.hpp"

#include "zsweep/raster/face_setup.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <variant>

#include "zsweep/core/worker_pool.hpp"
#include "zsweep/optics/any_integrator.hpp"
#include "zsweep/render/auto_optics.hpp"
#include "zsweep/render/sweep_frame.hpp"

namespace zs {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

Renderer::Renderer(const Scene& scene, const MeshTopology& topo, const FaceOctree* octree)
    : scene_(scene), topo_(topo), octree_(octree), pieces_(scene.tf) {}

const EmptySpace& Renderer::empty_space(const RenderOptions& options, double& seconds) {
  if (!options.skip_empty_space) return none_;
  if (!empty_) {
    const auto t0 = Clock::now();
    empty_ = find_empty_space(scene_, topo_, pieces_);
    seconds = seconds_since(t0);
  }
  return *empty_;
}

Frame Renderer::render(const Camera& camera, const RenderOptions& options) {
  Frame frame;
  render(camera, options, frame);
  return frame;
}

void Renderer::render(const Camera& camera, const RenderOptions& options, Frame& frame) {
  if (options.algorithm == Algorithm::Tiled && options.culling == Culling::Octree && !octree_)
    throw std::invalid_argument("octree culling needs the mesh's FaceOctree (build_face_octree)");
  // The whole frame, set-up included, runs on exactly `threads` workers of the shared pool, so
  // a 1-thread frame is a 1-thread measurement.
  const int threads = options.algorithm == Algorithm::Original ? 1 : std::max(1, options.threads);
  const ConcurrencyScope concurrency(threads);
  const auto t0 = Clock::now();
  if (frame.image.width != camera.width() || frame.image.height != camera.height())
    frame.image = Image::for_overwrite(camera.width(), camera.height());  // the tiles cover the screen
  frame.stats = FrameStats{};
  frame.tiles.clear();
#ifdef ZS_COUNT_INVARIANTS
  // A pixel no tile wrote stays NaN, which every image check in the tests rejects.
  std::fill(frame.image.rgba.begin(), frame.image.rgba.end(), std::numeric_limits<float>::quiet_NaN());
#endif
  const std::string requested = options.optics.name();
  auto known = optics_.find(requested);
  if (known == optics_.end()) known = optics_.emplace(requested, resolve_optics(scene_, pieces_, options.optics)).first;
  frame.stats.optics = known->second;
  const EmptySpace& empty = empty_space(options, frame.stats.empty_space_s);
  const auto t_view = Clock::now();
  make_view_setup(scene_, topo_, camera, &empty, view_, view_scratch_);
  frame.stats.view_setup_s = seconds_since(t_view);
  frame.stats.setup_s = seconds_since(t0);
  frame.stats.cells_skipped = empty.cells_skipped;
  frame.stats.cells_merged = empty.cells_merged;
  frame.stats.faces_skipped = empty.faces_skipped;
  const FrameInputs in{scene_, topo_, camera, options, view_, octree_, sweep_};
  std::visit([&](const auto& integrator) { sweep_frame(in, integrator, frame); },
             make_integrator(scene_.tf, frame.stats.optics.spec));
  frame.stats.total_s = seconds_since(t0);
  // Binning finds the undrawn faces on its way; the other paths never look at every face.
  if (options.algorithm == Algorithm::Original || options.culling == Culling::Octree)
    frame.stats.empty_faces = count_undrawn_faces(view_);
  ++frames_;
}

RendererMemory Renderer::memory() const {
  RendererMemory m;
  m.view_setup = view_setup_bytes(view_);
  m.setup_scratch = view_scratch_.bytes();
  m.empty_space = empty_ ? empty_->face_cells.capacity() * sizeof(empty_->face_cells[0]) : 0;
  m.bins = sweep_.culling.bin_bytes();
  m.culling_scratch = sweep_.culling.scratch_bytes();
  m.workers = sweep_.worker_bytes();
  return m;
}

}  // namespace zs
