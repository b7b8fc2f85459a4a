#include "reports/repro/experiments/optics.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "datasets/data_dir.hpp"
#include "datasets/image_io.hpp"
#include "datasets/transfer_function_io.hpp"
#include "datasets/segment_corpus.hpp"
#include "reports/lib/metrics.hpp"
#include "reports/lib/pareto.hpp"
#include "reports/lib/paper_figures.hpp"
#include "reports/lib/report_blocks.hpp"
#include "reports/lib/report_schema.hpp"
#include "zsweep/optics/any_integrator.hpp"
#include "zsweep/optics/reference_segment.hpp"
#include "zsweep/reference/reference_renderer.hpp"
#include "zsweep/render/render_frame.hpp"

namespace zs::reports {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

const char* kReference = "render_reference (long double adaptive Gauss-Kronrod, rel 1e-10)";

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

void say(const OpticsExperimentConfig& c, const std::string& what) {
  if (c.progress) c.progress(what);
}

// A timing block through the caller's gate (zsweep repro's TimingGate), or directly.
void timed(const OpticsExperimentConfig& c, const std::function<void()>& block) {
  if (c.timed) c.timed(block);
  else block();
}

json image_row(const OpticsDataset& d, int size, const std::string& optics, double frame_s, const ImageDiff& e) {
  return {{"dataset", d.name},
          {"stand_in", d.stand_in},
          {"size", size},
          {"optics", optics},
          {"frame_s", frame_s},
          {"max_abs", e.max_abs},
          {"rmse", e.rmse},
          {"pixels_over_1_255", e.pixels_over_1_255},
          {"non_finite", e.non_finite}};
}

// A frame time: the median of `repeats` renders through the caller's gate; the last frame kept.
double timed_frame_s(const OpticsExperimentConfig& cfg, const Scene& scene, const MeshTopology& topo, const Camera& camera,
                     const RenderOptions& o, Frame& f) {
  std::vector<double> times;
  timed(cfg, [&] {
    times.clear();
    for (int r = 0; r < std::max(1, cfg.image_repeats); ++r) {
      f = render_frame(scene, topo, camera, o);
      times.push_back(f.stats.total_s);
    }
  });
  return median(times);
}

// The datasets the transfer-function rows are measured on: the integrators' and the
// transfer-function-only ones.
std::vector<OpticsDataset> tf_row_datasets(const OpticsExperimentConfig& cfg) {
  std::vector<OpticsDataset> all = cfg.datasets;
  all.insert(all.end(), cfg.tf_only_datasets.begin(), cfg.tf_only_datasets.end());
  return all;
}

// The default renderer on one transfer function, beside linear-exact rendering every cell.
json tf_row(const OpticsExperimentConfig& cfg, const OpticsDataset& d, const std::string& tf_name, const Scene& scene,
            const Camera& camera) {
  ReferenceOptions ro;
  ro.threads = cfg.threads;
  const Image ref = render_reference(scene, camera, ro);
  RenderOptions fast;  // the defaults: auto optics, empty space skipped
  fast.threads = cfg.threads;
  RenderOptions exact = fast;
  exact.optics = OpticsSpec::parse("linear-exact");
  exact.skip_empty_space = false;
  Frame f, g;
  const double fast_s = timed_frame_s(cfg, scene, *d.topo, camera, fast, f);
  const double exact_s = timed_frame_s(cfg, scene, *d.topo, camera, exact, g);
  const ImageDiff e = compare_images(f.image, ref), ex = compare_images(g.image, ref);
  const OpticsChoice& c = f.stats.optics;
  return {{"dataset", d.name},
          {"stand_in", d.stand_in},
          {"transfer_function", tf_name},
          {"tf_knots_given", c.tf_knots_given},
          {"tf_knots", c.tf_knots},
          {"optics", c.spec.name()},
          {"error_bound", std::isfinite(c.error_bound) ? json(c.error_bound) : json(nullptr)},
          {"reason", c.reason},
          {"cells_skipped", f.stats.cells_skipped},
          {"cells_merged", f.stats.cells_merged},
          {"faces_skipped", f.stats.faces_skipped},
          {"frame_s", fast_s},
          {"max_abs", e.max_abs},
          {"exact_every_cell_frame_s", exact_s},
          {"exact_every_cell_max_abs", ex.max_abs}};
}

const json* find_tf_row(const json& r, const std::string& dataset_prefix, const std::string& tf) {
  if (!r.contains("tf_rows")) return nullptr;
  for (const json& row : r["tf_rows"])
    if (row["dataset"].get<std::string>().rfind(dataset_prefix, 0) == 0 && !row["stand_in"].get<bool>() &&
        row["transfer_function"] == tf)
      return &row;
  return nullptr;
}

// Issue 17's two frame ratios: a frame on `tf` against the same dataset's default-TF frame.
Claim tf_ratio_claim(const json& r, const std::string& id, const std::string& dataset, const std::string& tf, double goal,
                     const std::string& what) {
  const json* a = find_tf_row(r, dataset, tf);
  const json* b = find_tf_row(r, dataset, "default");
  if (!a || !b) return unmeasured_claim(id, dataset + " with " + tf + " was not measured (needs the real dataset)");
  const double ratio = (*a)["frame_s"].get<double>() / (*b)["frame_s"].get<double>();
  return measured_claim(id, ratio <= goal,
                        what + ": " + dataset + " with " + tf + " costs " + fmt("%.2f", ratio) + "x its default-TF frame (" +
                            fmt("%.4f", (*a)["frame_s"].get<double>()) + " s against " +
                            fmt("%.4f", (*b)["frame_s"].get<double>()) + " s; goal <= " + fmt("%.2f", goal) + "x)",
                        {{"ratio", ratio}, {"goal", goal}, {"frame_s", (*a)["frame_s"]}, {"default_frame_s", (*b)["frame_s"]}});
}

}  // namespace

std::vector<OpticsTfCase> optics_tf_cases(const std::string& spx_name) {
  std::vector<OpticsTfCase> cases;
  if (const auto path = find_data_file("authors/SPX.TF")) {
    const TransferFunctionFile f = read_transfer_function(*path);
    cases.push_back({"SPX.TF", f.tf, f.unit, {spx_name}});
  }
  cases.push_back({"upper40", builtin_transfer_function("upper40"), LengthUnit::Diagonal, {}});
  return cases;
}

const std::vector<std::string>& optics_settings() {
  static const std::vector<std::string> s = {
      "constant",          "taylor:1",           "taylor:4",     "taylor:16",    "linear-exact", "preintegrated:64",
      "preintegrated:256", "preintegrated:1024", "quadrature:1", "quadrature:2", "quadrature:4", "quadrature:8"};
  return s;
}

json run_optics_experiment(const OpticsExperimentConfig& cfg) {
  const std::vector<std::string>& names = optics_settings();
  const std::size_t n = cfg.segments;
  // Segment corpus: the built-in absorbing TF per unit length, cells up to 1/20 of that.
  const TransferFunction tf = builtin_transfer_function("default");
  const std::vector<SegmentCase> corpus = typical_segments(n, 0.05, 7);
  std::vector<SegmentLight> truth;
  truth.reserve(n);
  say(cfg, "reference integrals of " + std::to_string(n) + " corpus segments");
  for (const SegmentCase& c : corpus) truth.push_back(reference_segment(tf, c.s0, c.s1, c.length));

  std::vector<AnyIntegrator> integrators;
  std::vector<double> build_s;
  for (const std::string& name : names) {
    const auto t0 = Clock::now();
    integrators.push_back(make_integrator(tf, OpticsSpec::parse(name)));
    build_s.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  // Interleaved rounds, so machine noise hits every integrator alike; medians reported.
  say(cfg, "timing " + std::to_string(names.size()) + " integrators on the corpus");
  std::vector<std::vector<double>> ns(names.size());
  double checksum = 0;
  for (int round = 0; round < cfg.rounds; ++round) {
    std::vector<double> pass(names.size());  // a rerun round replaces its own numbers
    timed(cfg, [&] {
      for (std::size_t i = 0; i < names.size(); ++i) pass[i] = time_pass_ns(integrators[i], corpus, checksum);
    });
    for (std::size_t i = 0; i < names.size(); ++i) ns[i].push_back(pass[i]);
  }

  json settings = json::array();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const CorpusError e = corpus_error(integrators[i], corpus, truth);
    json s = {{"optics", names[i]},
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

  // Whole images.
  json images = json::array(), rows = json::array();
  for (const OpticsDataset& d : cfg.datasets) {
    const Scene scene = make_scene(*d.mesh, tf, LengthUnit::Diagonal);
    const Camera camera(single_view_spec(cfg.size), scene.bounds);
    ReferenceOptions ro;
    ro.threads = cfg.threads;
    say(cfg, d.name + " " + size_text(cfg.size) + ": reference image");
    const Image ref = render_reference(scene, camera, ro);
    if (!cfg.reference_png_dir.empty())
      write_png(cfg.reference_png_dir + "/optics-" + d.name.substr(0, d.name.find(':')) + "-reference.png", ref,
                PngAlpha::Opaque);
    for (const std::string& name : names) {
      say(cfg, d.name + " " + size_text(cfg.size) + ": " + name);
      RenderOptions o;
      o.threads = cfg.threads;
      o.optics = OpticsSpec::parse(name);
      Frame f;
      const double frame_s = timed_frame_s(cfg, scene, *d.topo, camera, o, f);
      const ImageDiff e = compare_images(f.image, ref);
      images.push_back(image_row(d, cfg.size, name, frame_s, e));
      json row = {{"integrator", name}, {"dataset", d.name}, {"time_s", frame_s}, {"error", error_json({kReference, e})}};
      rows.push_back(std::move(row));
    }
    // Early ray termination with the default integrator, on the saturating `dense` TF where
    // rays do become opaque: its effect on error and time.
    say(cfg, d.name + " " + size_text(cfg.size) + ": early termination on the dense TF");
    const Scene dense = make_scene(*d.mesh, builtin_transfer_function("dense"), LengthUnit::Diagonal);
    const Image dense_ref = render_reference(dense, camera, ro);
    for (double eps : {0.0, 1e-3, 1e-2}) {
      RenderOptions o;
      o.threads = cfg.threads;
      o.early_termination = eps;
      Frame f;
      timed(cfg, [&] { f = render_frame(dense, *d.topo, camera, o); });
      json im = image_row(d, cfg.size, o.optics.name(), f.stats.total_s, compare_images(f.image, dense_ref));
      im["transfer_function"] = "dense";
      im["early_termination"] = eps;
      im["entries_terminated"] = f.stats.counts.entries_terminated;
      images.push_back(std::move(im));
    }
  }

  // The default renderer on each transfer function.
  json tf_rows = json::array();
  for (const OpticsDataset& d : tf_row_datasets(cfg)) {
    const Camera camera(single_view_spec(cfg.size), make_scene(*d.mesh, tf, LengthUnit::Diagonal).bounds);
    say(cfg, d.name + " " + size_text(cfg.size) + ": the default renderer on the default TF");
    tf_rows.push_back(tf_row(cfg, d, "default", make_scene(*d.mesh, tf, LengthUnit::Diagonal), camera));
    for (const OpticsTfCase& t : cfg.tf_cases) {
      if (!t.datasets.empty() && std::find(t.datasets.begin(), t.datasets.end(), d.name) == t.datasets.end()) continue;
      say(cfg, d.name + " " + size_text(cfg.size) + ": the default renderer on " + t.name);
      tf_rows.push_back(tf_row(cfg, d, t.name, make_scene(*d.mesh, t.tf, t.unit), camera));
    }
  }

  // Pareto front over (ns per segment, worst image max_abs), ties included (pareto.hpp).
  for (auto& s : settings) {
    double worst = 0;
    for (const auto& im : images)
      if (im["optics"] == s["optics"] && !im.contains("early_termination"))
        worst = std::max(worst, im["max_abs"].get<double>());
    s["image_max_abs"] = worst;
  }
  std::vector<std::pair<double, double>> points;
  for (const auto& s : settings) points.emplace_back(s["ns_per_segment"].get<double>(), s["image_max_abs"].get<double>());
  const std::vector<bool> front = pareto_front(points);
  for (std::size_t i = 0; i < settings.size(); ++i) settings[i]["pareto"] = bool(front[i]);
  json results = {{"figure", "optics"},
          {"camera", camera_json(single_view_spec(cfg.size))},
          {"default_optics", RenderOptions{}.optics.name()},
          {"transfer_function", "default (built-in, absorbing), per bounding-box diagonal"},
          {"corpus",
           {{"segments", n},
            {"max_length", 0.05},
            {"seed", 7},
            {"max_scalar_change", 0.05},
            {"reference", "reference_segment, adaptive Gauss-Kronrod, rel 1e-12"},
            {"checksum", checksum}}},
          {"error_metric", "max abs and RMS over r, g, b and transmittance; images: over RGBA"},
          {"image_reference", kReference},
          {"settings", settings},
          {"images", images},
          {"tf_rows", tf_rows},
          {"rows", rows}};
  results["claims"] = claims_json(optics_claims(results));
  return results;
}

namespace {

// The default setting's two claims: its worst image error, and whether it is on the front.
void default_setting_claims(const json& r, std::vector<Claim>& out) {
  // `auto` chooses per scene: the setting judged is the one it chose on the default TF.
  std::string def = r["default_optics"].get<std::string>(), who = "the default integrator (" + def + ")";
  if (def == "auto" && r.contains("tf_rows"))
    for (const json& row : r["tf_rows"])
      if (row["transfer_function"] == "default") {
        def = row["optics"].get<std::string>();
        who = "auto's choice on the default TF (" + def + ")";
        break;
      }
  const json* d = nullptr;
  for (const json& s : r["settings"])
    if (s["optics"] == def) d = &s;
  if (!d) {
    out.push_back(unmeasured_claim("optics.default-under-1-255", who + " was not measured"));
    out.push_back(unmeasured_claim("optics.default-on-front", who + " was not measured"));
    return;
  }
  out.push_back(measured_claim("optics.default-under-1-255", (*d)["image_max_abs"].get<double>() <= 1.0 / 255,
                               who + " stays within " + fmt("%.2e", (*d)["image_max_abs"].get<double>()) +
                                   " of the reference on every image (1/255 = " + fmt("%.2e", 1.0 / 255) + ")",
                               {{"optics", def}, {"image_max_abs", (*d)["image_max_abs"]}}));
  std::string front;
  for (const json& s : r["settings"])
    if (s["pareto"].get<bool>()) front += (front.empty() ? "" : ", ") + s["optics"].get<std::string>();
  out.push_back(measured_claim("optics.default-on-front", (*d)["pareto"].get<bool>(),
                               who + " is on the speed-error Pareto front (" + front + "), at " +
                                   fmt("%.1f", (*d)["ns_per_segment"].get<double>()) + " ns per segment",
                               {{"front", front}, {"ns_per_segment", (*d)["ns_per_segment"]}}));
}

}  // namespace

std::vector<Claim> optics_claims(const json& r) {
  std::vector<Claim> out;
  default_setting_claims(r, out);
  if (r.contains("tf_rows") && !r["tf_rows"].empty()) {
    double worst = 0;
    std::string where;
    for (const json& row : r["tf_rows"])
      if (row["max_abs"].get<double>() >= worst) {
        worst = row["max_abs"].get<double>();
        where = row["dataset"].get<std::string>() + " with " + row["transfer_function"].get<std::string>();
      }
    out.push_back(measured_claim("optics.tf-rows-within-1-255", worst <= 1.0 / 255,
                                 "the default renderer stays within " + fmt("%.2e", worst) + " of the reference on every transfer function (worst: " +
                                     where + "; 1/255 = " + fmt("%.2e", 1.0 / 255) + ")",
                                 {{"worst_max_abs", worst}, {"where", where}}));
  } else {
    out.push_back(unmeasured_claim("optics.tf-rows-within-1-255", "no transfer-function rows were measured"));
  }
  out.push_back(tf_ratio_claim(r, "optics.many-knots-cost-little", "spx", "SPX.TF", 1.2,
                               "segment cost independent of the knot count"));
  out.push_back(tf_ratio_claim(r, "optics.empty-space-halves", "post", "upper40", 0.5, "empty space skipped"));
  return out;
}

std::string optics_markdown(const json& report, const std::string& plot_cmd) {
  const json& r = report["results"];
  std::string md = "# Segment integrators: speed against error\n\n";
  md += "Transfer function: " + r["transfer_function"].get<std::string>() +
        ". Corpus: " + std::to_string(r["corpus"]["segments"].get<std::size_t>()) +
        " seeded segments, lengths up to 0.05 diagonal, scalar change up to 0.05; reference: " +
        r["corpus"]["reference"].get<std::string>() + ". Errors: " + r["error_metric"].get<std::string>() + ".\n\n";
  md += "Default integrator: **" + r["default_optics"].get<std::string>() + "**.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& s : r["settings"])
    rows.push_back({s["optics"].get<std::string>(), fmt("%.1f", s["ns_per_segment"].get<double>()),
                    fmt("%.2e", s["corpus_max_abs"].get<double>()), fmt("%.2e", s["corpus_rms"].get<double>()),
                    fmt("%.2e", s["image_max_abs"].get<double>()), s["pareto"].get<bool>() ? "yes" : ""});
  md += markdown_table({"optics", "ns/segment", "corpus max abs", "corpus RMS", "worst image max abs", "Pareto"}, rows);
  rows.clear();
  for (const auto& im : r["images"])
    rows.push_back(
        {im["dataset"].get<std::string>() + (im["stand_in"].get<bool>() ? " (generated stand-in)" : ""),
         std::to_string(im["size"].get<int>()), im["optics"].get<std::string>(),
         im.contains("transfer_function") ? im["transfer_function"].get<std::string>() : std::string("default"),
         im.contains("early_termination") ? fmt("%g", im["early_termination"].get<double>()) : std::string("0"),
         fmt("%.3f", im["frame_s"].get<double>()), fmt("%.2e", im["max_abs"].get<double>()),
         fmt("%.2e", im["rmse"].get<double>()), std::to_string(im["pixels_over_1_255"].get<std::size_t>())});
  md += "\n" + markdown_table({"dataset", "size", "optics", "TF", "early termination", "frame s", "max abs", "RMSE",
                               "pixels > 1/255"},
                              rows);
  if (r.contains("tf_rows")) {
    rows.clear();
    for (const auto& t : r["tf_rows"])
      rows.push_back({t["dataset"].get<std::string>() + (t["stand_in"].get<bool>() ? " (generated stand-in)" : ""),
                      t["transfer_function"].get<std::string>(),
                      std::to_string(t["tf_knots_given"].get<std::size_t>()) + " -> " + std::to_string(t["tf_knots"].get<std::size_t>()),
                      t["optics"].get<std::string>(),
                      t["error_bound"].is_number() ? fmt("%.1e", t["error_bound"].get<double>()) : std::string("none"),
                      std::to_string(t["cells_skipped"].get<std::size_t>()), fmt("%.4f", t["frame_s"].get<double>()),
                      fmt("%.2e", t["max_abs"].get<double>()), fmt("%.4f", t["exact_every_cell_frame_s"].get<double>()),
                      fmt("%.2e", t["exact_every_cell_max_abs"].get<double>())});
    md += "\nThe default renderer (`--optics auto`, empty space skipped) on each transfer function, beside "
          "linear-exact rendering every cell:\n\n" +
          markdown_table({"dataset", "TF", "knots (given -> canonical)", "auto chose", "bound", "cells skipped", "frame s",
                          "max abs", "linear-exact, every cell: frame s", "its max abs"},
                         rows);
  }
  md += "\n" + claims_markdown(optics_claims(r));
  if (!plot_cmd.empty()) md += "\n![speed against error](optics.png)\n\nPlot made by: `" + plot_cmd + "`\n";
  return md;
}

namespace {

ReproArtefact run_optics(ReproContext& ctx) {
  const ReproPlan& plan = ctx.plan;
  OpticsExperimentConfig cfg;
  cfg.size = plan.optics_size;
  cfg.segments = static_cast<std::size_t>(plan.optics_segments);
  cfg.threads = static_cast<int>(std::max(1u, plan.cores));
  cfg.rounds = plan.optics_rounds;
  cfg.image_repeats = plan.optics_image_repeats;
  std::string names;
  for (const std::string& role : plan.optics_roles) {
    const LoadedDataset& d = ctx.data.get(role);
    cfg.datasets.push_back({d.role.spec, d.role.stand_in, &d.dataset.mesh, &d.topo});
    names += (names.empty() ? "" : ",") + d.role.spec;
  }
  for (const std::string& role : plan.optics_tf_only_roles) {
    const LoadedDataset& d = ctx.data.get(role);
    cfg.tf_only_datasets.push_back({d.role.spec, d.role.stand_in, &d.dataset.mesh, &d.topo});
    names += "," + d.role.spec;
  }
  cfg.tf_cases = optics_tf_cases(ctx.data.get("spx").role.spec);
  // 2 steps for the corpus, then per dataset a reference, the settings, the dense TF and the
  // transfer-function rows.
  int tf_steps = 0;
  for (const OpticsDataset& d : tf_row_datasets(cfg)) {
    tf_steps += 1;
    for (const OpticsTfCase& t : cfg.tf_cases)
      tf_steps += t.datasets.empty() || std::find(t.datasets.begin(), t.datasets.end(), d.name) != t.datasets.end();
  }
  const int steps = 2 + static_cast<int>(cfg.datasets.size() * (optics_settings().size() + 2)) + tf_steps;
  ctx.progress.begin("optics", "speed against error of the segment integrators", steps);
  cfg.progress = [&](const std::string& what) { ctx.progress.step(what); };
  cfg.timed = [&](const std::function<void()>& block) { ctx.gate.run([&] { block(); return 0; }); };
  const nlohmann::json results = run_optics_experiment(cfg);
  ctx.progress.end();
  ReproArtefact a = make_artefact("optics", "Speed against error of the segment integrators", "plot_optics.py",
                                  make_report("optics", ctx.context,
                                              inputs_json(names, results["camera"],
                                                          {{"threads", cfg.threads},
                                                           {"segments", cfg.segments},
                                                           {"rounds", cfg.rounds},
                                                           {"image_repeats", cfg.image_repeats}}),
                                              results));
  a.markdown = optics_markdown(a.report, "");
  return a;
}


}  // namespace

const Experiment& optics_experiment() {
  static const Experiment e{"optics", "speed against error of the segment integrators", {}, 10, 120,
                            [](ReproContext& ctx, const FinishedExperiments&) -> ExperimentOutput {
                              return {run_optics(ctx), {}};
                            },
                            optics_claims};
  return e;
}

}  // namespace zs::reports
