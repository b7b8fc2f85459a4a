// `zsweep optics`: speed against error of every segment integrator — ns per segment and error
// on a seeded segment corpus, and image error and frame time on real datasets — with the
// Pareto front, as reports/out/optics.{json,md,png}.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "datasets/data_dir.hpp"
#include "datasets/image_io.hpp"
#include "datasets/segment_corpus.hpp"
#include "zsweep/cli/commands.hpp"
#include "zsweep/cli/frame_json.hpp"
#include "zsweep/cli/scene_args.hpp"
#include "zsweep/cli/report_files.hpp"
#include "zsweep/mesh/mesh_topology.hpp"
#include "zsweep/optics/optics_spec.hpp"
#include "zsweep/optics/reference_segment.hpp"
#include "zsweep/reference/reference_renderer.hpp"
#include "zsweep/render/render_frame.hpp"

namespace zs::cli {
namespace {

using Clock = std::chrono::steady_clock;

const std::vector<std::string> kSettings = {
    "constant",         "taylor:1",          "taylor:4",          "taylor:16",          "linear-exact",
    "preintegrated:64", "preintegrated:256", "preintegrated:1024", "quadrature:1",      "quadrature:2",
    "quadrature:4",     "quadrature:8"};

struct CorpusError {
  double max_abs = 0, rms = 0;
};

CorpusError corpus_error(const AnyIntegrator& integ, const std::vector<SegmentCase>& corpus,
                         const std::vector<SegmentLight>& truth) {
  CorpusError e;
  double sum = 0;
  std::visit(
      [&](const auto& in) {
        for (std::size_t i = 0; i < corpus.size(); ++i) {
          const SegmentLight a = in.integrate(corpus[i].s0, corpus[i].s1, corpus[i].length);
          const SegmentLight& b = truth[i];
          for (double d : {a.r - b.r, a.g - b.g, a.b - b.b, a.transmittance - b.transmittance}) {
            e.max_abs = std::max(e.max_abs, std::fabs(d));
            sum += d * d;
          }
        }
      },
      integ);
  e.rms = std::sqrt(sum / (4.0 * corpus.size()));
  return e;
}

// One timed pass over the corpus; the checksum keeps the loop from being optimised away.
double time_pass_ns(const AnyIntegrator& integ, const std::vector<SegmentCase>& corpus, double& checksum) {
  const auto t0 = Clock::now();
  std::visit(
      [&](const auto& in) {
        double acc = 0;
        for (const SegmentCase& c : corpus) acc += in.integrate(c.s0, c.s1, c.length).r;
        checksum += acc;
      },
      integ);
  return std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / corpus.size();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Markdown table of the settings, then the per-image rows; the plot goes in after it is made.
std::string optics_markdown(const nlohmann::json& r, const std::string& plot_cmd) {
  std::string md = "# Segment integrators: speed against error\n\n";
  md += "Transfer function: " + r["transfer_function"].get<std::string>() + ". Corpus: " +
        std::to_string(r["corpus"]["segments"].get<std::size_t>()) + " seeded segments, lengths up to 0.05 diagonal, scalar change up to 0.05; reference: " +
        r["corpus"]["reference"].get<std::string>() + ". Errors: " + r["error_metric"].get<std::string>() + ".\n\n";
  md += "Default integrator: **" + r["default_optics"].get<std::string>() + "**.\n\n";
  md += "| optics | ns/segment | corpus max abs | corpus RMS | worst image max abs | Pareto |\n|---|---|---|---|---|---|\n";
  for (const auto& s : r["settings"])
    md += "| " + s["optics"].get<std::string>() + " | " + fmt("%.1f", s["ns_per_segment"].get<double>()) + " | " +
          fmt("%.2e", s["corpus_max_abs"].get<double>()) + " | " + fmt("%.2e", s["corpus_rms"].get<double>()) + " | " +
          fmt("%.2e", s["image_max_abs"].get<double>()) + " | " + (s["pareto"].get<bool>() ? "yes" : "") + " |\n";
  md += "\n| dataset | size | optics | TF | early termination | frame s | max abs | RMSE | pixels > 1/255 |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& im : r["images"])
    md += "| " + im["dataset"].get<std::string>() + (im["stand_in"].get<bool>() ? " (generated stand-in)" : "") + " | " +
          std::to_string(im["size"].get<int>()) + " | " + im["optics"].get<std::string>() + " | " +
          (im.contains("transfer_function") ? im["transfer_function"].get<std::string>() : std::string("default")) + " | " +
          (im.contains("early_termination") ? fmt("%g", im["early_termination"].get<double>()) : std::string("0")) + " | " +
          fmt("%.3f", im["frame_s"].get<double>()) + " | " + fmt("%.2e", im["max_abs"].get<double>()) + " | " +
          fmt("%.2e", im["rmse"].get<double>()) + " | " + std::to_string(im["pixels_over_1_255"].get<std::size_t>()) + " |\n";
  if (!plot_cmd.empty()) md += "\n![speed against error](optics.png)\n\nPlot made by: `" + plot_cmd + "`\n";
  return md;
}

std::string plot_report_after(const std::string& out, const nlohmann::json& report) {
  write_report_files(out, "optics", report, optics_markdown(report, ""));
  const std::string cmd = plot_report(out, "optics", "plot_optics.py");
  if (!cmd.empty()) write_report_files(out, "optics", report, optics_markdown(report, cmd));
  return cmd;
}

}  // namespace

int cmd_optics(int argc, char** argv) {
  Args args("optics", "Speed against error of every segment integrator: ns per segment and error against the\n"
                      "reference integral on a seeded corpus, and image error and frame time on SPX, Blunt Fin and\n"
                      "Post (generated stand-ins without the data directory) with the absorbing `default` TF.");
  args.option("out", "DIR", "output directory", "reports/out")
      .option("size", "N", "image size for the whole-image errors", "512")
      .option("segments", "N", "corpus size", "100000")
      .option("threads", "T", "threads for the image renders", std::to_string(std::max(1u, std::thread::hardware_concurrency())))
      .flag("quick", "small corpus and 128² images (for CI)");
  if (!args.parse(argc, argv)) return 0;
  const bool quick = args.flag_set("quick");
  const std::string out = args.str("out");
  const int size = quick ? 128 : static_cast<int>(args.integer("size", 16, 4096));
  const std::size_t n = quick ? 20000 : static_cast<std::size_t>(args.integer("segments", 1000, 10000000));
  const int threads = static_cast<int>(args.integer("threads", 1, 1024));
  std::filesystem::create_directories(out);

  // Segment corpus: the built-in absorbing TF per unit length, cells up to 1/20 of that.
  const TransferFunction tf = builtin_transfer_function("default");
  const std::vector<SegmentCase> corpus = typical_segments(n, 0.05, 7);
  std::vector<SegmentLight> truth;
  truth.reserve(n);
  for (const SegmentCase& c : corpus) truth.push_back(reference_segment(tf, c.s0, c.s1, c.length));
  std::fprintf(stderr, "optics: %zu reference segments done\n", n);

  std::vector<AnyIntegrator> integrators;
  std::vector<double> build_s;
  for (const std::string& name : kSettings) {
    const auto t0 = Clock::now();
    integrators.push_back(make_integrator(tf, OpticsSpec::parse(name)));
    build_s.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  // Interleaved rounds, so machine noise hits every integrator alike; medians reported.
  std::vector<std::vector<double>> ns(kSettings.size());
  double checksum = 0;
  for (int round = 0; round < (quick ? 3 : 7); ++round)
    for (std::size_t i = 0; i < kSettings.size(); ++i) ns[i].push_back(time_pass_ns(integrators[i], corpus, checksum));

  nlohmann::json settings = nlohmann::json::array();
  for (std::size_t i = 0; i < kSettings.size(); ++i) {
    const CorpusError e = corpus_error(integrators[i], corpus, truth);
    nlohmann::json s = {{"optics", kSettings[i]},
                        {"ns_per_segment", median(ns[i])},
                        {"corpus_max_abs", e.max_abs},
                        {"corpus_rms", e.rms},
                        {"build_s", build_s[i]}};
    if (const auto* p = std::get_if<PreintegratedIntegrator>(&integrators[i])) {
      s["table_bytes"] = p->table_bytes();
      s["table_build_s"] = p->build_seconds();
    }
    settings.push_back(std::move(s));
  }
  std::fprintf(stderr, "optics: corpus timings done (checksum %g)\n", checksum);

  // Whole images.
  const bool have_data = find_data_dir().has_value();
  const std::vector<std::string> datasets =
      have_data ? std::vector<std::string>{"spx", "bluntfin", "post"}
                : std::vector<std::string>{"gaussians:24", "marschner-lobb:24", "nonconvex:8"};
  nlohmann::json images = nlohmann::json::array();
  for (const std::string& name : datasets) {
    const Dataset d = load_dataset(name);
    const MeshTopology topo = build_topology(d.mesh);
    const Scene scene = make_scene(d.mesh, tf, LengthUnit::Diagonal);
    CameraSpec cs;
    cs.width = cs.height = size;
    cs.rot_y_deg = 30;
    cs.rot_x_deg = 20;
    const Camera camera(cs, scene.bounds);
    ReferenceOptions ro;
    ro.threads = threads;
    const Image ref = render_reference(scene, camera, ro);
    write_output_image(out + "/optics-" + name.substr(0, name.find(':')) + "-reference.png", ref);
    for (std::size_t i = 0; i < kSettings.size(); ++i) {
      RenderOptions o;
      o.threads = threads;
      o.optics = OpticsSpec::parse(kSettings[i]);
      std::vector<double> times;
      Frame f;
      for (int r = 0; r < (quick ? 1 : 3); ++r) {
        f = render_frame(scene, topo, camera, o);
        times.push_back(f.stats.total_s);
      }
      const ImageDiff e = compare_images(f.image, ref);
      images.push_back({{"dataset", name},
                        {"stand_in", !have_data},
                        {"size", size},
                        {"optics", kSettings[i]},
                        {"frame_s", median(times)},
                        {"max_abs", e.max_abs},
                        {"rmse", e.rmse},
                        {"pixels_over_1_255", e.pixels_over_1_255},
                        {"non_finite", e.non_finite}});
      std::fprintf(stderr, "optics: %s %s max_abs %.2e\n", name.c_str(), kSettings[i].c_str(), e.max_abs);
    }
    // Early ray termination with the default integrator, on the saturating `dense` TF where
    // rays do become opaque: its effect on error and time.
    const Scene dense = make_scene(d.mesh, builtin_transfer_function("dense"), LengthUnit::Diagonal);
    const Image dense_ref = render_reference(dense, camera, ro);
    for (double eps : {0.0, 1e-3, 1e-2}) {
      RenderOptions o;
      o.threads = threads;
      o.early_termination = eps;
      const Frame f = render_frame(dense, topo, camera, o);
      const ImageDiff e = compare_images(f.image, dense_ref);
      images.push_back({{"dataset", name},     {"stand_in", !have_data}, {"size", size},
                        {"optics", o.optics.name()}, {"transfer_function", "dense"}, {"early_termination", eps},
                        {"frame_s", f.stats.total_s}, {"entries_terminated", f.stats.counts.entries_terminated},
                        {"max_abs", e.max_abs}, {"rmse", e.rmse},     {"pixels_over_1_255", e.pixels_over_1_255},
                        {"non_finite", e.non_finite}});
    }
  }

  // Pareto front over (ns per segment, worst image max_abs): no other setting is both faster
  // and more accurate.
  for (auto& s : settings) {
    double worst = 0;
    for (const auto& im : images)
      if (im["optics"] == s["optics"] && !im.contains("early_termination")) worst = std::max(worst, im["max_abs"].get<double>());
    s["image_max_abs"] = worst;
  }
  for (auto& s : settings) {
    bool dominated = false;
    for (const auto& t : settings)
      dominated |= t["ns_per_segment"].get<double>() < s["ns_per_segment"].get<double>() &&
                   t["image_max_abs"].get<double>() < s["image_max_abs"].get<double>();
    s["pareto"] = !dominated;
  }
  const nlohmann::json report = {{"schema_version", 1},
                                 {"kind", "optics"},
                                 {"default_optics", RenderOptions{}.optics.name()},
                                 {"transfer_function", "default (built-in, absorbing), per bounding-box diagonal"},
                                 {"corpus", {{"segments", n}, {"max_length", 0.05}, {"seed", 7}, {"max_scalar_change", 0.05},
                                             {"reference", "reference_segment, adaptive Gauss-Kronrod, rel 1e-12"}}},
                                 {"error_metric", "max abs and RMS over r, g, b and transmittance; images: over RGBA"},
                                 {"settings", settings},
                                 {"images", images}};
  const std::string plot = plot_report_after(out, report);
  std::printf("%s/optics.json\n", out.c_str());
  (void)plot;
  return 0;
}

}  // namespace zs::cli
