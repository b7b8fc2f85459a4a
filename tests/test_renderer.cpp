// The Renderer kept across frames (issue 18): a turntable's frames equal single-frame renders
// bit for bit whatever changes between frames (view, size, policy, threads, empty space), its
// buffers stop growing once a view has been seen, and its memory accounting adds up to the
// array sizes the mesh implies.
#include <catch2/catch.hpp>

#include "datasets/generators.hpp"
#include "datasets/registry.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/render/render_frame.hpp"
#include "zsweep/render/renderer.hpp"

using namespace zs;

namespace {

// Invisible below 0.35: empty-space skipping has cells to skip.
const TransferFunction kLowEmpty{{0.0, 0.35, 0.5, 1.0},
                                 {{0, 0, 0, 0}, {0, 0, 0, 0}, {0.2, 0.8, 0.4, 1.5}, {1.0, 0.3, 0.1, 4.0}}};

struct Fixture {
  TetMesh mesh;
  MeshTopology topo;
  FaceOctree octree;
  Scene scene;
  explicit Fixture(const TransferFunction& tf) {
    GridFieldSpec g;
    g.nx = g.ny = g.nz = 6;
    g.jitter = 0.3;
    mesh = generate_grid_field(g);
    topo = build_topology(mesh);
    octree = build_face_octree(mesh, topo, 16);
    scene = make_scene(mesh, tf, LengthUnit::Diagonal);
  }
  Camera view(double rot_y, int size = 48, Projection p = Projection::Orthographic) const {
    CameraSpec spec;
    spec.width = size;
    spec.height = size - 6;
    spec.rot_y_deg = rot_y;
    spec.rot_x_deg = -15;
    spec.projection = p;
    return Camera(spec, scene.bounds);
  }
};

void require_same_frame(const Frame& got, const Frame& want) {
  REQUIRE(image_hash(got.image) == image_hash(want.image));
  for_each_sweep_count([&](const char* name, auto field, CountMerge) {
    INFO(name);
    REQUIRE(got.stats.counts.*field == want.stats.counts.*field);
  });
  REQUIRE(got.stats.empty_faces == want.stats.empty_faces);
  REQUIRE(got.stats.cells_skipped == want.stats.cells_skipped);
  // Summed over workers' peaks, which depend on which worker took which tile: fixed on one.
  if (want.stats.threads == 1) REQUIRE(got.stats.peak_list_bytes == want.stats.peak_list_bytes);
  REQUIRE(got.tiles.size() == want.tiles.size());
  for (std::size_t t = 0; t < got.tiles.size(); ++t) {
    REQUIRE(got.tiles[t].candidate_faces == want.tiles[t].candidate_faces);
    REQUIRE(got.tiles[t].counts.vertices_swept == want.tiles[t].counts.vertices_swept);
  }
}

RenderOptions options(const std::string& tiling, int threads, Culling culling = Culling::Bins) {
  RenderOptions o;
  o.tiling = TilingSpec::parse(tiling);
  o.threads = threads;
  o.culling = culling;
  return o;
}

}  // namespace

TEST_CASE("turntable frames of one renderer equal single-frame renders bitwise", "[renderer]") {
  const Fixture fx(kLowEmpty);
  Renderer renderer(fx.scene, fx.topo, &fx.octree);
  Frame reused;  // its image is reused between frames of the same size
  struct Step {
    double rot_y;
    int size;
    RenderOptions o;
    Projection p = Projection::Orthographic;
  };
  RenderOptions original;
  original.algorithm = Algorithm::Original;
  RenderOptions keep = options("4x4", 2);
  keep.skip_empty_space = false;
  const std::vector<Step> steps{
      {0, 48, options("4x4", 1)},           {36, 48, options("4x4", 2)},
      {72, 48, options("3x5", 3, Culling::Octree)}, {108, 64, options("16x16", 2)},
      {144, 32, options("adaptive", 2)},    {180, 48, original},
      {216, 48, keep},                      {252, 48, options("4x4", 1, Culling::Octree), Projection::Perspective},
      {288, 48, options("4x4", 3)},         {324, 48, options("1x1", 1)}};
  bool skipped_some = false;
  for (const Step& s : steps) {
    INFO("rot_y " << s.rot_y << " size " << s.size);
    const Camera cam = fx.view(s.rot_y, s.size, s.p);
    renderer.render(cam, s.o, reused);
    const Frame single = render_frame(fx.scene, fx.topo, cam, s.o, &fx.octree);
    require_same_frame(reused, single);
    skipped_some |= reused.stats.cells_skipped > 0;
  }
  REQUIRE(skipped_some);
  REQUIRE(renderer.frames() == steps.size());
}

TEST_CASE("a renderer's set-up arrays and bins stop growing once every view was seen", "[renderer]") {
  const Fixture fx(builtin_transfer_function("default"));
  Renderer renderer(fx.scene, fx.topo);
  const RenderOptions o = options("4x4", 2);
  Frame f;
  renderer.render(fx.view(0), o, f);
  const float* image = f.image.rgba.data();
  // A second turn needs no more bins than the largest view of the first. (Per-worker keys are
  // left out: which worker sweeps the largest tile is the dynamic scheduler's choice.)
  for (int v = 1; v < 10; ++v) renderer.render(fx.view(36.0 * v), o, f);
  const RendererMemory after_one_turn = renderer.memory();
  for (int v = 0; v < 10; ++v) renderer.render(fx.view(36.0 * v), o, f);
  const RendererMemory after_two = renderer.memory();
  REQUIRE(after_two.view_setup == after_one_turn.view_setup);
  REQUIRE(after_two.setup_scratch == after_one_turn.setup_scratch);
  REQUIRE(after_two.bins == after_one_turn.bins);
  REQUIRE(after_two.bins > 0);
  REQUIRE(f.image.rgba.data() == image);  // the frame's image was reused, not reallocated
}

TEST_CASE("renderer memory by component adds up to the sizes the mesh implies", "[renderer]") {
  const Fixture fx(builtin_transfer_function("default"));
  Renderer renderer(fx.scene, fx.topo);
  REQUIRE(renderer.memory().view_setup == 0);
  REQUIRE(renderer.memory().workers == 0);
  const int threads = 3;
  const Camera cam = fx.view(20);
  const Frame f = renderer.render(cam, options("4x4", threads));
  const RendererMemory m = renderer.memory();
  const std::size_t nv = fx.mesh.vertex_count(), nf = fx.topo.face_count();
  // Fresh arrays resized once hold exactly their elements: per vertex and per cell only.
  REQUIRE(f.stats.counts.faces_projected > 0);
  REQUIRE(m.view_setup == nv * (sizeof(Vec3) + sizeof(SnappedVertex) + sizeof(double) + sizeof(float)));
  REQUIRE(m.setup_scratch == fx.mesh.cell_count() * sizeof(float));
  // Each worker stamps every vertex; its keys hold at least its largest tile's candidates.
  std::size_t most_candidates = 0;
  for (const TileRecord& t : f.tiles) most_candidates = std::max<std::size_t>(most_candidates, t.candidate_faces);
  REQUIRE(m.workers >= threads * nv * sizeof(std::uint32_t) + most_candidates * sizeof(std::uint64_t));
  REQUIRE(m.workers <= threads * (nv * sizeof(std::uint32_t) + nf * sizeof(std::uint64_t)));
  // The bins list every candidate of every tile once: their items are the sum over tiles.
  std::size_t listed = 0;
  for (const TileRecord& t : f.tiles) listed += t.candidate_faces;
  REQUIRE(m.bins >= listed * sizeof(std::uint64_t));
  // ... and the binning worker's scratch held them all at once (one chunk), with a stamp and a
  // count per tile.
  REQUIRE(m.culling_scratch >= listed * sizeof(FaceBins::Listed) + (2 * f.tiles.size() + 1) * sizeof(std::uint32_t));
  REQUIRE(m.total() == m.view_setup + m.setup_scratch + m.empty_space + m.bins + m.culling_scratch + m.workers);
}
