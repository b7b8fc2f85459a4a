// `zsweep render`: one view with the ZSWEEP sweep, its statistics, and optionally its error
// against the reference renderer.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include <sys/resource.h>

#include "cli/common/image_output.hpp"
#include "cli/common/render_option_args.hpp"
#include "cli/common/scene_args.hpp"
#include "cli/zsweep/commands.hpp"
#include "counters/counters_json.hpp"
#include "counters/process_counters.hpp"
#include "counters/region_counters.hpp"
#include "counters/thread_counters.hpp"
#include "datasets/image_io.hpp"
#include "reports/lib/frame_json.hpp"
#include "reports/lib/machine_load.hpp"
#include "reports/lib/record_paths.hpp"
#include "reports/lib/report_schema.hpp"
#include "zsweep/core/worker_pool.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/reference/reference_renderer.hpp"
#include "zsweep/render/renderer.hpp"

namespace zs::cli {

using reports::options_json;
using reports::tiles_json;

namespace {

// Threads of this process now (Linux: the entries of /proc/self/task); 0 where unknown.
std::size_t process_thread_count() {
  std::error_code ec;
  std::size_t n = 0;
  for (std::filesystem::directory_iterator it("/proc/self/task", ec), end; !ec && it != end; it.increment(ec)) ++n;
  return ec ? 0 : n;
}

// Peak memory by component: what each structure holds (its capacity, or the part it touches)
// beside the process's peak resident set; "other" is the rest (allocator slack, libraries, the
// loader's freed buffers).
nlohmann::json memory_json(const TetMesh& mesh, const MeshTopology& topo, const FaceOctree* octree,
                           const RendererMemory& renderer, const Frame& frame) {
  nlohmann::json c = {
      {"mesh_points", mesh.points.capacity() * sizeof(mesh.points[0])},
      {"mesh_scalars", mesh.scalars.capacity() * sizeof(mesh.scalars[0])},
      {"mesh_tets", mesh.tets.capacity() * sizeof(mesh.tets[0])},
      // Sizes, not capacities: the topology reserves room for 4·cells faces and touches only
      // the pages of the faces it finds.
      {"topology_faces", topo.faces.size() * sizeof(topo.faces[0])},
      {"topology_face_cells", topo.face_cells.size() * sizeof(topo.face_cells[0])},
      {"topology_cell_faces", topo.cell_faces.capacity() * sizeof(topo.cell_faces[0])},
      {"topology_vertex_cells", topo.vertex_cells.bytes()},
      {"topology_cell_orientation", topo.cell_orientation.capacity()},
      {"octree", octree ? octree->bytes() : 0},
      {"view_setup", renderer.view_setup},
      {"view_setup_scratch", renderer.setup_scratch},
      {"empty_space", renderer.empty_space},
      {"bins", renderer.bins},
      {"culling_scratch", renderer.culling_scratch},
      {"worker_scratch", renderer.workers},
      {"image", frame.image.rgba.capacity() * sizeof(float)},
      {"pixel_lists_peak", frame.stats.peak_list_bytes}};
  std::size_t sum = 0;
  for (const auto& [name, bytes] : c.items()) sum += bytes.get<std::size_t>();
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const std::size_t peak_rss = static_cast<std::size_t>(ru.ru_maxrss) * 1024;  // Linux: KiB
  return {{"components_bytes", c},
          {"accounted_bytes", sum},
          {"peak_rss_bytes", peak_rss},
          {"other_bytes", peak_rss > sum ? peak_rss - sum : 0},
          {"peak_rss_bytes_per_cell", mesh.cell_count() ? double(peak_rss) / mesh.cell_count() : 0.0},
          {"accounted_bytes_per_cell", mesh.cell_count() ? double(sum) / mesh.cell_count() : 0.0}};
}

}  // namespace

int cmd_render(int argc, char** argv) {
  Args args("render", "Render one view with ZSWEEP. Prints the frame totals as JSON; --stats adds per-tile records.");
  declare_scene_args(args);
  declare_image_output_args(args);
  args.option("out", "FILE", "output image, .png or .pfm")
      .option("stats", "FILE", "write frame totals and per-tile statistics as JSON");
  declare_render_option_args(args);
  args.flag("counters", "read per-thread counters per tile and per frame; reports why when unavailable")
      .option("events", "LIST", "counter events. papi: hardware presets or native names, and the sweep's own counts "
              "as software-defined events sde:::zsweep::FIELD (faces_projected, entries_inserted, segments_integrated, "
              "composite_passes, peak_list_length, peak_list_bytes, ...); perf-sw: task-clock, page-faults, "
              "minor-faults, major-faults, context-switches, cpu-migrations; clock: THREAD_CPU_NS, WALL_NS. "
              "Default: the backend's own list",
              "PAPI_L1_DCM,PAPI_L2_DCM,PAPI_TLB_DM,PAPI_TOT_CYC,PAPI_TOT_INS")
      .option("counter-backend", "B", "papi (hardware events where a PMU exists, SDEs everywhere), perf-sw (Linux "
              "software events through perf_event_open), or clock (per-thread CPU and wall time)", "papi")
      .option("repeat", "N", "render N times and report the median frame time", "1")
      .option("turntable", "N", "render N views rotated uniformly about y from --rot-y (Table 1's protocol) with one "
              "renderer that keeps its buffers across frames; the record lists every frame's times and page faults "
              "and their mean; --out writes the last frame", "0")
      .option("out-each", "FILE", "with --turntable: write every frame, FILE's stem suffixed -000, -001, ...")
      .flag("check-reference", "also render the reference and report the image error against it");
  if (!args.parse(argc, argv)) return 0;
  RenderOptions o = render_options_from_args(args);
  const int repeat = static_cast<int>(args.integer("repeat", 1, 1000));
  const int turntable = static_cast<int>(args.integer("turntable", 0, 3600));
  if (turntable > 0 && repeat > 1) throw UsageError("zsweep render: --turntable and --repeat exclude each other");
  if (args.has("out-each") && turntable == 0) throw UsageError("zsweep render: --out-each needs --turntable");
  // --threads bounds the whole process, loading included: the shared worker pool never grows
  // past it, so the frames' threads are the process's threads.
  const ConcurrencyScope concurrency(o.threads);

  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const auto t_load = Clock::now();
  const SceneSetup s = load_scene(args);
  const double load_s = since(t_load);
  const auto t_check = Clock::now();
  const MeshCheck check = check_mesh(s.dataset->mesh);
  if (!check.ok()) throw std::runtime_error(s.dataset->source + ": " + check.error);
  const double check_s = since(t_check);
  const auto t_topology = Clock::now();
  const MeshTopology topo = build_topology(s.dataset->mesh);
  const double topology_s = since(t_topology);
  std::unique_ptr<FaceOctree> octree;
  const auto t_octree = Clock::now();
  if (o.algorithm == Algorithm::Tiled && o.culling == Culling::Octree)
    octree = std::make_unique<FaceOctree>(build_face_octree(s.dataset->mesh, topo));
  const double octree_s = since(t_octree);
  // Counters are always probed so every report says whether they were available, and why not.
  const std::string backend = args.str("counter-backend");
  if (backend != "papi" && backend != "perf-sw" && backend != "clock")
    throw UsageError("zsweep render: --counter-backend must be papi, perf-sw or clock, got '" + backend + "'");
  const CounterBackend kind = parse_counter_backend(backend);
  std::string events = args.str("events");
  if (!args.has("events")) {
    events.clear();
    for (const std::string& e : default_events_for(kind)) events += (events.empty() ? "" : ",") + e;
  }
  RegionCounters counters(args.flag_set("counters") ? CounterSpec::parse_events(events, kind)
                                                    : CounterSpec{{}, CounterBackend::Null});
  const TileObserver observer{&RegionCounters::tile_begin_hook, &RegionCounters::tile_end_hook, &counters};
  if (args.flag_set("counters")) o.tile_observer = &observer;
  FrameCounters frame_counters;
  Frame frame;
  std::vector<double> times;
  Renderer renderer(s.scene, topo, octree.get());
  // One camera per frame: the given one, or the turntable's views about y from it.
  const int frames = turntable > 0 ? turntable : repeat;
  auto frame_camera = [&](int i) {
    if (turntable == 0) return s.camera;
    CameraSpec cs = s.camera.spec();
    cs.rot_y_deg += 360.0 * i / turntable;
    return Camera(cs, s.scene.bounds);
  };
  nlohmann::json per_frame = nlohmann::json::array();
  const reports::LoadSnapshot load_from = reports::load_snapshot();
  for (int r = 0; r < frames; ++r) {
    const Camera camera = frame_camera(r);
    counters.begin_frame();
    ProcessCounters process;
    renderer.render(camera, o, frame);
    const ProcessCounts faults = process.end();
    frame_counters = counters.end_frame();
    times.push_back(frame.stats.total_s);
    if (turntable > 0) {
      const FrameStats& st = frame.stats;
      per_frame.push_back({{"rot_y_deg", camera.spec().rot_y_deg}, {"total_s", st.total_s}, {"setup_s", st.setup_s},
                           {"empty_space_s", st.empty_space_s}, {"view_setup_s", st.view_setup_s},
                           {"cull_s", st.cull_s}, {"sweep_s", st.sweep_s}, {"page_faults", faults.page_faults()},
                           {"process_counters", process_counts_json(faults)}, {"image_hash", image_hash(frame.image)}});
      if (args.has("out-each")) {
        const std::filesystem::path out(args.str("out-each"));
        char suffix[16];
        std::snprintf(suffix, sizeof suffix, "-%03d", r);
        write_output_image((out.parent_path() / (out.stem().string() + suffix + out.extension().string())).string(),
                           frame.image, args);
      }
    }
    if (frames > 1) std::fprintf(stderr, "\rrender: %d/%d", r + 1, frames);
  }
  const reports::MachineLoad load = reports::machine_load(load_from, reports::load_snapshot());
  if (frames > 1) std::fputc('\n', stderr);
  nlohmann::json turntable_json;
  if (turntable > 0) {
    double sum = 0, later = 0;
    for (double t : times) sum += t;
    for (std::size_t i = 1; i < times.size(); ++i) later += times[i];
    turntable_json = {{"views", turntable},
                      {"rotation", "uniform about the y axis from the camera's rot_y"},
                      {"frames", per_frame},
                      {"mean_total_s", sum / times.size()},
                      {"mean_total_after_first_s", times.size() > 1 ? nlohmann::json(later / (times.size() - 1)) : nlohmann::json()}};
  }
  const RendererMemory mem = renderer.memory();
  std::sort(times.begin(), times.end());
  if (args.has("out")) write_output_image(args.str("out"), frame.image, args);

  // One "frame" record: on stdout without the tile records, in --stats with them.
  reports::ReportContext context = reports::current_context(command_line("zsweep render", argc, argv));
  context.load = {{"before", nullptr}, {"during", reports::machine_load_json(load, context.machine.cores)}};
  nlohmann::json inputs = s.describe();
  inputs["dataset_info"] = inputs["dataset"];
  inputs["dataset"] = s.dataset->name;
  inputs["options"] = options_json(o);
  std::optional<reports::ImageError> error;
  if (args.flag_set("check-reference"))
    error = reports::ImageError{"render_reference (long double adaptive Gauss-Kronrod, rel 1e-10)",
                                compare_images(frame.image, render_reference(s.scene, s.camera))};
  nlohmann::json results = reports::frame_results(frame, error ? &*error : nullptr, false);
  results["median_total_s"] = times[times.size() / 2];
  results["repeat"] = repeat;
  if (turntable > 0) results["turntable"] = turntable_json;
  results["renderer_bytes"] = {{"view_setup", mem.view_setup}, {"setup_scratch", mem.setup_scratch},
                               {"empty_space", mem.empty_space}, {"bins", mem.bins},
                               {"culling_scratch", mem.culling_scratch},
                               {"workers", mem.workers}, {"total", mem.total()}};
  results["image_hash"] = image_hash(frame.image);
  results["runtime"] = {{"pool_threads_started", WorkerPool::shared().threads_started()},
                        {"process_threads", process_thread_count()}};
  if (args.has("out")) results["out"] = args.str("out");
  // The view-independent phases before the first frame (load: read, subdivide, scene).
  results["preparation_s"] = {{"load", load_s}, {"check", check_s}, {"topology", topology_s}, {"octree", octree_s}};
  results["memory"] = memory_json(s.dataset->mesh, topo, octree.get(), mem, frame);
  nlohmann::json record = reports::make_report("frame", context, inputs, results);
  record["counters"] = args.flag_set("counters")
                           ? counters_json(counters.availability(), frame_counters.frame, frame.tiles.size())
                           : counters_json(probe_counters(CounterSpec{}));
  if (args.has("stats")) {
    nlohmann::json full = record;
    full["results"]["tiles"] = tiles_json(frame.tiles);
    if (counters.active()) {
      const std::vector<TileCounters> per_tile = counters.tiles();
      for (std::size_t i = 0; i < per_tile.size() && i < frame.tiles.size(); ++i)
        full["results"]["tiles"][i]["counters"] = counter_values_json(per_tile[i].values);
    }
    reports::write_report(args.str("stats"), full);
  }
  const std::string cwd_record = std::filesystem::current_path().string() + "/stdout.json";
  std::printf("%s\n", reports::relative_paths(record, reports::path_roots_for(cwd_record)).dump(2).c_str());
  return 0;
}

}  // namespace zs::cli
