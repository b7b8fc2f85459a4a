#include "reports/repro/experiments/table1.hpp"

#include <algorithm>
#include <map>
#include <optional>

#include "datasets/data_dir.hpp"
#include "datasets/transfer_function_io.hpp"
#include "reports/lib/frame_disturbance.hpp"
#include "reports/lib/host_probe.hpp"
#include "reports/lib/metrics.hpp"
#include "reports/lib/paper_figures.hpp"
#include "reports/lib/report_blocks.hpp"
#include "reports/lib/report_schema.hpp"
#include "reports/repro/series.hpp"
#include "counters/process_counters.hpp"
#include "zsweep/render/renderer.hpp"

namespace zs::reports {

using nlohmann::json;

namespace {

json view_set_json(const ReproPlan& plan, const std::vector<int>& sizes) {
  return {{"views", plan.views},
          {"rotation", "uniform about the y axis"},
          {"rot_y_deg", uniform_y_rotation(plan.views)},
          {"rot_x_deg", 0},
          {"sizes", sizes},
          {"projection", "orthographic"},
          {"zoom", 1}};
}

json table1_options(const ReproPlan& plan) {
  return {{"algorithm", "tiled"},
          {"scheduler", "dynamic"},
          {"tiling", "square tiles of " + std::to_string(plan.tile_pixels) + " pixels (size/" +
                         std::to_string(plan.tile_pixels) + " tiles per side)"},
          {"culling", "bins"},
          {"allocator", "pool"},
          {"optics", RenderOptions{}.optics.name()},
          {"transfer_function", "default (built-in); SPX also with the authors' SPX.TF where the data directory has it"},
          {"measured_processors", measured_processors(plan.table1_processors, plan.cores)},
          {"simulated",
           "the schedule simulator on each view's 1-thread tile costs; set-up and culling by Amdahl's "
           "law fitted to the measured 1- and 2-processor times, the latter divided by the contention the "
           "2-processor sweep shows against its simulation"}};
}

std::string series_label(const DatasetRole& r, int size) { return r.label + " " + size_text(size); }

std::string notes_markdown(const json& results) {
  std::string md;
  for (const json& n : results["notes"]) md += "- " + n.get<std::string>() + "\n";
  return md;
}

// Table 1 as the paper prints it, with ours beside: one row per processor count, one column per
// dataset and size, each cell "paper / ours (ours/paper)"; simulated cells marked *.
std::string side_by_side_markdown(const json& series) {
  std::vector<std::string> header{"p"};
  for (const json& s : series) header.push_back(s["label"].get<std::string>());
  std::vector<std::vector<std::string>> rows;
  std::vector<int> ps;
  for (const json& s : series)
    for (const json& pt : s["points"])
      if (std::find(ps.begin(), ps.end(), pt["processors"].get<int>()) == ps.end()) ps.push_back(pt["processors"]);
  std::sort(ps.begin(), ps.end());
  for (int p : ps) {
    std::vector<std::string> row{std::to_string(p)};
    for (const json& s : series) {
      const json* pt = series_point(s, p);
      if (!pt) {
        row.push_back("-");
        continue;
      }
      const std::string ours = fmt("%.3g", (*pt)["time_s"].get<double>()) + ((*pt)["source"] == "simulated" ? "*" : "");
      const json& paper = (*pt)["paper_time_s"];
      row.push_back(paper.is_null() ? "- / " + ours
                                    : fmt("%.2f", paper.get<double>()) + " / " + ours + " (" +
                                          fmt("%.3g", (*pt)["time_s"].get<double>() / paper.get<double>()) + ")");
    }
    rows.push_back(std::move(row));
  }
  return markdown_table(header, rows);
}

// Whether two frames of one view have the same tiles, in the same order.
bool same_tiles(const Frame& a, const Frame& b) {
  if (a.tiles.size() != b.tiles.size()) return false;
  for (std::size_t t = 0; t < a.tiles.size(); ++t)
    if (!(a.tiles[t].rect == b.tiles[t].rect)) return false;
  return true;
}

// The share of a frame's work that its busiest worker swept, each tile weighed by its thread CPU
// in the 1-processor frame of the same view. Tiles go to workers as they free up, so the shares
// follow the workers' speeds in that very frame, whatever the host did between frames; nullopt
// where the two frames' tiles differ.
std::optional<double> busiest_worker_share(const Frame& one, const Frame& at) {
  if (!same_tiles(one, at)) return std::nullopt;
  double total = 0;
  std::map<int, double> by_worker;
  for (std::size_t t = 0; t < at.tiles.size(); ++t) {
    total += one.tiles[t].cpu_s;
    by_worker[at.tiles[t].worker] += one.tiles[t].cpu_s;
  }
  if (!(total > 0)) return std::nullopt;
  double most = 0;
  for (const auto& [worker, cpu] : by_worker) most = std::max(most, cpu);
  return most / total;
}

// The thread CPU a frame's tiles took over what the same tiles took in the 1-processor frame of
// the same view (nullopt where the two frames' tiles differ): above 1 where the same work cost
// more with every core busy.
std::optional<double> tile_cpu_ratio(const Frame& one, const Frame& at) {
  if (!same_tiles(one, at)) return std::nullopt;
  double cpu_one = 0, cpu_at = 0;
  for (std::size_t t = 0; t < at.tiles.size(); ++t) {
    cpu_one += one.tiles[t].cpu_s;
    cpu_at += at.tiles[t].cpu_s;
  }
  if (!(cpu_one > 0)) return std::nullopt;
  return cpu_at / cpu_one;
}

// When the last of a frame's workers began its first tile, from the start of the sweep: a worker
// the pool woke late, or one whose core was busy, starts its share of the tiles late.
double last_worker_start_s(const Frame& f) {
  std::map<int, double> first;
  for (const TileRecord& t : f.tiles) {
    auto [it, fresh] = first.emplace(t.worker, t.start_s);
    if (!fresh) it->second = std::min(it->second, t.start_s);
  }
  double last = 0;
  for (const auto& [worker, start] : first) last = std::max(last, start);
  return last;
}

// A per-view field's values at p processors over a series' views (those that recorded it).
std::vector<double> view_values(const json& series, const char* field, int p) {
  std::vector<double> values;
  const std::string at = std::to_string(p);
  if (series.contains("views"))
    for (const json& v : series["views"])
      if (v.contains(field) && v[field].contains(at)) values.push_back(v[field][at]);
  return values;
}

// The median over a series' views of its busiest worker's share at p processors (nullopt: none
// recorded).
std::optional<double> median_busiest_share(const json& series, int p) {
  const std::vector<double> shares = view_values(series, "busiest_worker_share", p);
  if (shares.empty()) return std::nullopt;
  return median(shares);
}

// A measured 2-processor point whose views recorded their busiest worker's share.
struct TwoProcessorCell {
  std::string label;
  double speedup, share;
  double cpu_ratio;  // median over views of its tiles' CPU against the 1-processor frame's (1: not recorded)
  double off_core;   // the most tile time a 2-processor frame of it spent off its cores (0: not recorded)
};
std::vector<TwoProcessorCell> two_processor_cells(const json& series) {
  std::vector<TwoProcessorCell> cells;
  for (const json& s : series) {
    const json* two = series_point(s, 2);
    const std::optional<double> w = median_busiest_share(s, 2);
    if (!two || (*two)["source"] != "measured" || !w) continue;
    const std::vector<double> ratios = view_values(s, "tile_cpu_ratio", 2), off = view_values(s, "tile_time_off_core", 2);
    cells.push_back({s["label"], (*two)["speedup"], *w, ratios.empty() ? 1.0 : median(ratios),
                     off.empty() ? 0.0 : *std::max_element(off.begin(), off.end())});
  }
  return cells;
}

// A 2-processor speedup counts as what its workers allow when speedup × share reaches this.
constexpr double kWorkersAllow = 0.9;

// A measured speedup counts as above its processor count beyond this share of p.
constexpr double kAboveP = 1.02;

// A measured speedup above its processor count, against its own measurements: the speedups of
// its views one by one (each view's p = 1 and p frames rendered back to back) and the host
// probe timed around those frames.
struct OverProcessorCount {
  int views = 0;
  double low = 0, high = 0;  // the views' speedups
  MeanInterval ci;           // of their mean
  double probe_ratio = 1;    // probe time around the p = 1 frames over that around the p frames
  double corrected = 0;      // the speedup over the probe ratio
  // The fastest p = 1 frame over the fastest p frame: disturbance only ever adds time, so the
  // fastest frames are the least disturbed (the views of a turntable do similar work).
  double fastest_one_s = 0, fastest_at_s = 0, fastest_speedup = 0;
  // p = 2: the busiest worker's share of the work (median over views, 0: not recorded), and the
  // pair's speedup over the slower of the two cores alone, 1/(1 − share).
  double share = 0, over_slower = 0;
  bool explained = false;

  std::string describe() const {
    if (views < 2) return "no per-view times recorded";
    return std::to_string(views) + " views' speedups " + fmt("%.2f", low) + "-" + fmt("%.2f", high) + ", 95% interval " +
           fmt("%.2f", ci.low) + "-" + fmt("%.2f", ci.high) + " of their mean; the host probe took " +
           fmt("%.3f", probe_ratio) + "x as long around the p=1 frames, " + fmt("%.2f", corrected) +
           " corrected; fastest frames " + fmt("%.3g", fastest_one_s) + " s at p=1 and " + fmt("%.3g", fastest_at_s) +
           " s, a speedup of " + fmt("%.2f", fastest_speedup) +
           (share > 0 ? "; the busiest worker at " + fmt("%.3f", share) + " of the work, 1/(1 - w) = " +
                            fmt("%.2f", over_slower)
                      : "");
  }
};

OverProcessorCount over_processor_count(const json& series, int p, double speedup) {
  OverProcessorCount o;
  o.corrected = speedup;
  if (!series.contains("views")) return o;
  const std::string one = "1", at = std::to_string(p);
  std::vector<double> ratios, probe_one, probe_at, frames_one, frames_at;
  for (const json& v : series["views"]) {
    const json& f = v["frame_s"];
    if (!f.contains(one) || !f.contains(at) || f[at].get<double>() <= 0) continue;
    ratios.push_back(f[one].get<double>() / f[at].get<double>());
    frames_one.push_back(f[one]);
    frames_at.push_back(f[at]);
    if (v.contains("host_probe_s") && v["host_probe_s"].contains(one) && v["host_probe_s"].contains(at)) {
      probe_one.push_back(v["host_probe_s"][one]);
      probe_at.push_back(v["host_probe_s"][at]);
    }
  }
  o.views = static_cast<int>(ratios.size());
  if (o.views < 2) return o;
  o.low = *std::min_element(ratios.begin(), ratios.end());
  o.high = *std::max_element(ratios.begin(), ratios.end());
  o.ci = mean_interval_95(ratios);
  o.probe_ratio = probe_ratio(probe_one, probe_at);
  o.corrected = speedup / o.probe_ratio;
  o.fastest_one_s = *std::min_element(frames_one.begin(), frames_one.end());
  o.fastest_at_s = *std::min_element(frames_at.begin(), frames_at.end());
  o.fastest_speedup = o.fastest_one_s / o.fastest_at_s;
  if (const std::optional<double> w = median_busiest_share(series, p); p == 2 && w && *w < 1) {
    o.share = *w;
    o.over_slower = 1 / (1 - *w);
  }
  // Or the 1-processor frames had the slower core: within what the pair allows over it.
  o.explained = o.ci.low <= p || o.corrected <= kAboveP * p || o.fastest_speedup <= kAboveP * p ||
                (o.over_slower > 0 && speedup <= kAboveP * o.over_slower);
  return o;
}

// The measured 2-processor speedups beside their busiest worker's share of the work (see
// table1.two-processor-speedup-workers).
std::string workers_markdown(const json& series) {
  std::vector<std::vector<std::string>> rows;
  for (const TwoProcessorCell& c : two_processor_cells(series))
    rows.push_back({c.label, fmt("%.2f", c.speedup), fmt("%.3f", c.share), fmt("%.2f", 1 / c.share),
                    c.share < 1 ? fmt("%.2f", 1 / (1 - c.share)) : "-", fmt("%.2f", c.speedup * c.share),
                    fmt("%.3f", c.cpu_ratio), fmt("%.2f", c.speedup * c.share * c.cpu_ratio), fmt("%.3f", c.off_core)});
  if (rows.empty()) return "";
  return "\n## Two processors against their workers\n\nThe busiest worker's share of each 2-processor frame's work "
         "(its tiles weighed by their thread CPU in the 1-processor frame of the same view; median over views): the "
         "pair's speedup over its faster core alone is 1/share, over its slower one 1/(1 - share). Tile CPU: the 2-processor "
         "frame's tiles' thread CPU over the same tiles' in the 1-processor frame (median over views; above 1 where the "
         "same work cost more with both cores busy). Off core: the most of its tile time that a kept 2-processor "
         "frame's workers spent off their cores.\n\n" +
         markdown_table({"dataset, size", "p=2 speedup", "busiest worker's share", "1/share", "1/(1 - share)",
                         "speedup × share", "tile CPU at 2 / at 1", "speedup × share × tile CPU", "off core"},
                        rows);
}

}  // namespace

std::vector<Claim> table1_claims(const json& r) {
  std::vector<Claim> out;
  const json& series = r["series"];
  // No measured speedup above its processor count: Table 1's sanity. A point above it is
  // explained only by measurements: the spread of its views' own speedups (p inside the 95%
  // interval of their mean), the host probe's change of speed between its p = 1 and p frames,
  // its fastest frames (the least disturbed) giving a speedup within p, or, at p = 2, its
  // workers' shares of the work allowing it over the slower core.
  {
    json above = json::array();
    double worst = 0;
    int measured = 0, unexplained = 0;
    std::string detail;
    for (const json& s : series)
      for (const json& pt : s["points"]) {
        if (pt["source"] != "measured" || pt["processors"] == 1) continue;
        ++measured;
        const int p = pt["processors"];
        const double speedup = pt["speedup"], per = speedup / p;
        worst = std::max(worst, per);
        if (per <= kAboveP) continue;
        const OverProcessorCount o = over_processor_count(s, p, speedup);
        unexplained += !o.explained;
        above.push_back({{"series", s["label"]}, {"processors", p}, {"speedup", speedup}, {"views", o.views},
                         {"view_speedup_min", o.low}, {"view_speedup_max", o.high}, {"interval_95", {o.ci.low, o.ci.high}},
                         {"host_probe_ratio", o.probe_ratio}, {"probe_corrected_speedup", o.corrected},
                         {"fastest_frame_speedup", o.fastest_speedup},
                         {"explained", o.explained}});
        if (!detail.empty()) detail += "; ";
        detail += s["label"].get<std::string>() + " p=" + std::to_string(p) + " " + fmt("%.2f", speedup) + " (" +
                  o.describe() + (o.explained ? ")" : ": not explained)");
      }
    const json evidence = {{"highest_speedup_per_processor", worst}, {"above", above}};
    if (measured == 0)
      out.push_back(unmeasured_claim("table1.no-speedup-above-p", "no multi-processor point was measured here"));
    else if (above.empty())
      out.push_back(measured_claim("table1.no-speedup-above-p", true,
                                   "no measured speedup exceeds its processor count by more than " + fmt("%.0f", 100 * (kAboveP - 1)) + "% (highest: " +
                                       fmt("%.2f", worst) + " of p, over " + std::to_string(measured) + " measured points)",
                                   evidence));
    else
      out.push_back(measured_claim(
          "table1.no-speedup-above-p", unexplained == 0,
          "no measured speedup exceeds its processor count beyond what its own measurements show (highest: " +
              fmt("%.2f", worst) + " of p, over " + std::to_string(measured) + " measured points; " +
              std::to_string(above.size()) + " above " + fmt("%.2f", kAboveP) + " of p, " + std::to_string(unexplained) + " of them unexplained: " +
              detail + ")",
          evidence));
  }
  // Measured 2-processor speedups against the paper's, cell by cell (the paper's are 1.94-1.99).
  {
    double lo = 1e9, hi = 0, paper_lo = 1e9, paper_hi = 0;
    int cells = 0;
    json ev = json::array();
    for (const json& s : series) {
      const json* one = series_point(s, 1);
      const json* two = series_point(s, 2);
      const auto p1 = paper_table1_seconds(s["role"], s["size"], 1), p2 = paper_table1_seconds(s["role"], s["size"], 2);
      if (!one || !two || (*two)["source"] != "measured" || !p1 || !p2) continue;
      ++cells;
      const double ours = (*two)["speedup"].get<double>(), theirs = *p1 / *p2;
      lo = std::min(lo, ours / theirs), hi = std::max(hi, ours / theirs);
      paper_lo = std::min(paper_lo, theirs), paper_hi = std::max(paper_hi, theirs);
      ev.push_back({{"series", s["label"]}, {"ours", ours}, {"paper", theirs}});
    }
    const std::string paper = "2-processor speedups " + fmt("%.2f", paper_lo) + "-" + fmt("%.2f", paper_hi) + " (Table 1)";
    if (cells == 0)
      out.push_back(unmeasured_claim("table1.two-processor-speedup",
                                     "no measured 2-processor point at a size of the paper's Table 1", "Table 1, p = 2"));
    else
      out.push_back(measured_claim("table1.two-processor-speedup", lo >= 0.9,
                                   "measured 2-processor speedups are " + fmt("%.2f", lo) + "-" + fmt("%.2f", hi) +
                                       " times the paper's on the same " + std::to_string(cells) + " cells",
                                   {{"cells", ev}}, paper));
  }
  // Measured 2-processor speedups against what their own workers allow. With two uneven cores,
  // workers at speeds v_fast and v_slow share a frame's work as v_fast : v_slow, so the busiest
  // worker's share w says how uneven the pair was in that frame; the pair's speedup over the
  // faster core alone is 1/w (over the slower one, 1/(1 − w)). So speedup × w reaches 1 where the
  // 1-processor frames had the faster core and sharing the frame cost nothing.
  {
    const std::vector<TwoProcessorCell> cells = two_processor_cells(series);
    double lo = 1e9, hi = 0;
    int short_cells = 0;
    json ev = json::array();
    std::string below;
    for (const TwoProcessorCell& c : cells) {
      const double e = c.speedup * c.share;
      lo = std::min(lo, e), hi = std::max(hi, e);
      short_cells += e < kWorkersAllow;
      ev.push_back({{"series", c.label}, {"speedup", c.speedup}, {"busiest_worker_share", c.share}, {"speedup_times_share", e},
                    {"tile_cpu_ratio", c.cpu_ratio}, {"most_tile_time_off_core", c.off_core}});
      if (c.speedup < 1.8) {
        if (!below.empty()) below += "; ";
        below += c.label + " " + fmt("%.2f", c.speedup) + ", its busiest worker at " + fmt("%.3f", c.share) +
                 " of the work (1/w = " + fmt("%.2f", 1 / c.share) + "), its tiles at " + fmt("%.3f", c.cpu_ratio) +
                 "x their 1-processor CPU, its frames at most " + fmt("%.1f", 100 * c.off_core) +
                 "% of their tile time off their cores";
      }
    }
    if (cells.empty())
      out.push_back(unmeasured_claim("table1.two-processor-speedup-workers",
                                     "no measured 2-processor point with its workers' shares recorded"));
    else
      out.push_back(measured_claim(
          "table1.two-processor-speedup-workers", short_cells == 0,
          "measured 2-processor speedups times their busiest worker's share of the work (median over views; 1: as "
          "fast as the two workers' own speeds allow over the faster one) are " + fmt("%.2f", lo) + "-" + fmt("%.2f", hi) +
              " on " + std::to_string(cells.size()) + " cells, " + std::to_string(short_cells) + " under " +
              fmt("%.2f", kWorkersAllow) + (below.empty() ? "; none under 1.8" : "; under 1.8: " + below),
          {{"cells", ev}}));
  }
  // Throughput at 1024² on 16 processors, the abstract's figure (simulated beyond the cores here).
  {
    const json* best = nullptr;
    const json* best_pt = nullptr;
    for (const json& s : series)
      if (s["size"] == 1024 && s.contains("cells"))
        if (const json* pt = series_point(s, 16); pt && (!best || s["cells"].get<double>() > (*best)["cells"].get<double>()))
          best = &s, best_pt = pt;
    const std::string paper = "about " + fmt("%.0f", paper::kTetsPerSecond1024 / 1e3) + " thousand tets/s at 1024² (abstract)";
    if (!best)
      out.push_back(unmeasured_claim("table1.tets-per-second", "no 1024² series in this run", paper));
    else {
      const double rate = (*best)["cells"].get<double>() / (*best_pt)["time_s"].get<double>();
      out.push_back(measured_claim("table1.tets-per-second", rate >= paper::kTetsPerSecond1024,
                                   (*best)["label"].get<std::string>() + " on 16 processors (" +
                                       (*best_pt)["source"].get<std::string>() + "): " + fmt("%.3g", rate) + " tets/s, " +
                                       fmt("%.1f", rate / paper::kTetsPerSecond1024) + "x the paper's",
                                   {{"series", (*best)["label"]}, {"cells", (*best)["cells"]}, {"time_s", (*best_pt)["time_s"]},
                                    {"tets_per_s", rate}},
                                   paper));
    }
  }
  // Efficiency on 16 processors on the largest workload, against the abstract's 83%.
  {
    const json* largest = nullptr;
    for (const json& s : series)
      if (s.contains("cells") && series_point(s, 16) &&
          (!largest || s["cells"].get<double>() * s["size"].get<double>() >
                           (*largest)["cells"].get<double>() * (*largest)["size"].get<double>()))
        largest = &s;
    const std::string paper = fmt("%.0f", 100 * paper::kEfficiency16) + "% on 16 processors (abstract)";
    if (!largest)
      out.push_back(unmeasured_claim("table1.efficiency-16", "no 16-processor point in this run", paper));
    else {
      const json& pt = *series_point(*largest, 16);
      const double e = pt["efficiency"].get<double>();
      out.push_back(measured_claim("table1.efficiency-16", e >= paper::kEfficiency16,
                                   "efficiency on 16 processors (" + pt["source"].get<std::string>() + ") of the largest workload, " +
                                       (*largest)["label"].get<std::string>() + ": " + fmt("%.2f", e),
                                   {{"series", (*largest)["label"]}, {"efficiency", e}, {"source", pt["source"]}}, paper));
    }
  }
  // Every cell beside the paper's: the ratio's range (two decades of hardware apart).
  {
    double lo = 1e300, hi = 0;
    int cells = 0;
    for (const json& s : series)
      for (const json& pt : s["points"])
        if (!pt["paper_time_s"].is_null() && pt["paper_time_s"].get<double>() > 0) {
          ++cells;
          const double q = pt["time_s"].get<double>() / pt["paper_time_s"].get<double>();
          lo = std::min(lo, q), hi = std::max(hi, q);
        }
    if (cells == 0)
      out.push_back(unmeasured_claim("table1.faster-than-paper", "no cell of the paper's Table 1 in this run", "Table 1"));
    else
      out.push_back(measured_claim("table1.faster-than-paper", hi < 1,
                                   "each of the " + std::to_string(cells) + " cells takes " + fmt("%.3g", lo) + "-" +
                                       fmt("%.3g", hi) + " times the paper's time",
                                   {{"cells", cells}, {"ratio_min", lo}, {"ratio_max", hi}}, "Table 1 on " + paper_machine()));
  }
  return out;
}

ReproArtefact run_table1(ReproContext& ctx) {
  const ReproPlan& plan = ctx.plan;
  const std::vector<int> measured = measured_processors(plan.table1_processors, plan.cores);
  const std::vector<double> views = uniform_y_rotation(plan.views);
  // Progress work per frame: pixels plus twice the cells (sweep and set-up cost, roughly), so the
  // ETA does not take SPX3 at 2048² for SPX at 512².
  auto frame_work = [](const std::string& role, int size) {
    const PaperDatasetSize* s = paper_dataset_size(role);
    return double(size) * size + 2.0 * 1000 * (s && s->cells_k ? *s->cells_k : 0);
  };
  double work = 0;
  for (const std::string& role : plan.table1_roles)
    for (int size : plan.table1_sizes) work += frame_work(role, size) * views.size() * measured.size();

  // The authors' own transfer function on SPX, where the data directory has it: the paper's
  // dataset with the function its authors ship with it, beside the built-in default's rows.
  std::optional<TransferFunctionFile> spx_tf;
  if (ctx.data.have_data() && std::find(plan.table1_roles.begin(), plan.table1_roles.end(), "spx") != plan.table1_roles.end())
    if (const auto path = find_data_file("authors/SPX.TF")) spx_tf = read_transfer_function(*path);
  if (spx_tf)
    for (int size : plan.table1_sizes) work += frame_work("spx", size) * views.size() * measured.size();
  ctx.progress.begin("table1", "Table 1, rendering times (" + std::to_string(plan.views) + " views)", work);

  json series = json::array();
  bool all_identical = true;
  std::string names;
  // One series: the dataset `d` through `scene` (its mesh, some transfer function) at `size`.
  auto measure_series = [&](const std::string& role, const DatasetRole& r, const LoadedDataset& d, const Scene& scene,
                            int size, const std::string& tf_label) {
    const std::string tiling = tiling_for_size(size, plan.tile_pixels);
    const std::string label = series_label(r, size) + (tf_label.empty() ? "" : " " + tf_label);
    std::vector<FrameTiming> one;
    std::map<int, std::vector<FrameTiming>> at;
    bool identical = true;
    // One renderer per series, as a turntable renders: an untimed warm-up frame (the first
    // view, on the most threads) faults its buffers in, so no timed frame pays first touch —
    // which would otherwise fall on whichever p is rendered first.
    Renderer renderer(scene, d.topo);
    ProcessCounters warm_counters;
    renderer.render(repro_camera(d, size, views.front()), repro_options(tiling, SchedulerKind::Dynamic, measured.back()));
    const ProcessCounts warm = warm_counters.end();
    std::map<int, std::vector<std::uint64_t>> faults_at;
    std::string fault_source = "unavailable";
    json per_view = json::array();
    for (std::size_t v = 0; v < views.size(); ++v) {
      const Camera cam = repro_camera(d, size, views[v]);
      // Interleaved per view, so a noisy spell on a shared machine hits every p alike; the
      // gate reruns a view whose frames other processes disturbed.
      std::vector<std::uint64_t> view_faults;
      std::vector<double> view_probes;
      const std::vector<Frame> frames = ctx.gate.run([&] {
        std::vector<Frame> fs;
        view_faults.clear();
        view_probes.clear();
        for (int p : measured) {
          ctx.progress.step(label + " " + tiling + " view " + std::to_string(v + 1) + "/" + std::to_string(views.size()) +
                                " p=" + std::to_string(p),
                            frame_work(role, size));
          ProcessCounters counters;
          double probe_s = 0;
          fs.push_back(probed([&] { return renderer.render(cam, repro_options(tiling, SchedulerKind::Dynamic, p)); },
                              probe_s));
          const ProcessCounts c = counters.end();
          view_faults.push_back(c.page_faults());
          view_probes.push_back(probe_s);
          fault_source = c.perf_complete() ? "perf software events" : "getrusage";
        }
        return fs;
      }, OffCoreJudge{});
      json view = {{"view", v}, {"rot_y_deg", views[v]}, {"frame_s", json::object()}, {"host_probe_s", json::object()},
                   {"busiest_worker_share", json::object()}, {"tile_time_off_core", json::object()},
                   {"tile_cpu_ratio", json::object()}, {"phases_s", json::object()},
                   {"last_worker_start_s", json::object()}};
      const auto first = std::find(measured.begin(), measured.end(), 1);
      const Frame* frame_one = first == measured.end() ? nullptr : &frames[first - measured.begin()];
      for (std::size_t i = 0; i < frames.size(); ++i) {
        if (frame_one && measured[i] > 1) {
          if (const std::optional<double> w = busiest_worker_share(*frame_one, frames[i]))
            view["busiest_worker_share"][std::to_string(measured[i])] = *w;
          if (const std::optional<double> r = tile_cpu_ratio(*frame_one, frames[i]))
            view["tile_cpu_ratio"][std::to_string(measured[i])] = *r;
        }
        identical &= image_hash(frames[i].image) == image_hash(frames.front().image);
        (measured[i] == 1 ? one : at[measured[i]]).push_back(frame_timing(frames[i]));
        faults_at[measured[i]].push_back(view_faults[i]);
        view["frame_s"][std::to_string(measured[i])] = frames[i].stats.total_s;
        view["host_probe_s"][std::to_string(measured[i])] = view_probes[i];
        view["tile_time_off_core"][std::to_string(measured[i])] = tile_time_off_core(frames[i]);
        const FrameStats& st = frames[i].stats;
        view["phases_s"][std::to_string(measured[i])] = {{"setup", st.setup_s}, {"cull", st.cull_s}, {"sweep", st.sweep_s}};
        if (measured[i] > 1) view["last_worker_start_s"][std::to_string(measured[i])] = last_worker_start_s(frames[i]);
      }
      per_view.push_back(std::move(view));
    }
    if (one.empty()) throw std::logic_error("table1: p = 1 must be measured");
    const ScalingSeries pts = measure_then_simulate(one, at, plan.table1_processors, SchedulerKind::Dynamic, ctx.sim);
    SeriesInfo info{label, role, r.describe(), r.stand_in, size, tiling, "dynamic"};
    // A stand-in is not the paper's dataset: no paper time beside it.
    json s = series_json(info, pts, [&](int p) { return r.stand_in ? std::nullopt : paper_table1_seconds(role, size, p); });
    s["cells"] = d.counts.cells;
    s["transfer_function"] = tf_label.empty() ? "default" : tf_label;
    json per_p = json::object();
    for (const auto& [p, faults] : faults_at) per_p[std::to_string(p)] = faults;
    s["page_faults"] = {{"source", fault_source},
                        {"warmup_frame", warm.page_faults()},
                        {"per_frame_by_processors", per_p},
                        {"renderer_bytes", renderer.memory().total()}};
    s["views"] = std::move(per_view);
    s["images_identical_across_processors"] = identical;
    all_identical &= identical;
    series.push_back(std::move(s));
  };
  for (const std::string& role : plan.table1_roles) {
    const DatasetRole r = dataset_role(role, ctx.data.have_data());
    if (!ctx.data.is_loaded(role)) ctx.progress.note("loading " + r.describe());
    const LoadedDataset& d = ctx.data.get(role);
    names += (names.empty() ? "" : ",") + r.spec;
    for (int size : plan.table1_sizes) measure_series(role, r, d, d.scene, size, "");
  }
  if (spx_tf) {
    const DatasetRole r = dataset_role("spx", ctx.data.have_data());
    const LoadedDataset& d = ctx.data.get("spx");
    const Scene scene = make_scene(d.dataset.mesh, spx_tf->tf, spx_tf->unit);
    for (int size : plan.table1_sizes) measure_series("spx", r, d, scene, size, "SPX.TF");
  }
  ctx.progress.end();

  json notes = json::array();
  notes.push_back("Times are whole frames (view set-up, culling, tile sweeps) in seconds, the mean over " +
                  std::to_string(plan.views) + " views rotated uniformly about y; p=" +
                  std::to_string(measured.back()) + " and below measured on this machine (" +
                  std::to_string(plan.cores) + " hardware threads), the rest simulated (marked *).");
  notes.push_back("Each series renders with one renderer kept across its frames; an untimed warm-up frame of the first "
                  "view faults the renderer's buffers in first, and each series records the page faults of every "
                  "timed frame.");
  notes.push_back("A fixed host probe (about 2 ms of single-thread work on data in the core's caches) is timed just before "
                  "and just after every timed frame; each series keeps every view's frame times and probes, and a "
                  "speedup above its processor count is set against its views' own speedups and the probe's change.");
  notes.push_back("Each view's multi-processor frames record their busiest worker's share of the work, the tiles weighed "
                  "by their thread CPU in the view's 1-processor frame: the two cores' speeds in that very frame.");
  notes.push_back("Each view records every frame's set-up, culling and sweep times, and for p > 1 when the last of "
                  "its workers began its first tile (from the start of the sweep) and its tiles' thread CPU over the same "
                  "tiles' in the 1-processor frame.");
  notes.push_back("Each frame records the share of its tile time its workers were off their cores (each tile's wall time "
                  "less its thread CPU time: the core ran something else), and a view is rendered again, within the "
                  "gate's retries, when a frame's share exceeds " + fmt("%.0f", 100 * kMostTimeOffCore) +
                  "%: a frame on every core loses its time to any process that wakes, one on fewer cores leaves it a core.");
  notes.push_back("Tiling: square tiles of " + std::to_string(plan.tile_pixels) +
                  " pixels, dynamic scheduler (the paper's tile counter). The paper's own tiling for Table 1 is not "
                  "known here.");
  notes.push_back("The paper's times: " + paper_source() + ".");
  if (spx_tf)
    notes.push_back("The SPX.TF columns render SPX with the authors' own transfer function (" +
                    std::to_string(spx_tf->tf.knots.size()) + " knots, authors/SPX.TF in the data directory) beside the "
                    "built-in default's; the paper's time beside them is the same SPX cell.");
  if (ctx.data.have_data() == false) notes.push_back("Datasets are generated stand-ins (no data directory).");
  if (plan.mode == ReproMode::Quick)
    notes.push_back("--quick: sizes 4x smaller than the paper's, " + std::to_string(plan.views) +
                    " views, SPX3 left out.");
  notes.push_back(std::string("Images bitwise identical across processor counts: ") + (all_identical ? "yes" : "NO"));

  json results = {{"figure", "table1"}, {"title", "Table 1: rendering times"}, {"series", series}, {"notes", notes}};
  results["claims"] = claims_json(table1_claims(results));
  ReproArtefact a = make_artefact(
      "table1", "Table 1: rendering times", "plot_repro.py",
      make_report("scaling-series", ctx.context,
                  inputs_json(names, view_set_json(plan, plan.table1_sizes), table1_options(plan)), results));
  a.markdown = "# Table 1: rendering times (seconds per frame)\n\nEach cell: the paper's time on " + paper_machine() +
               " / ours (ours / paper's); * simulated.\n\n" + side_by_side_markdown(series) + "\n" +
               claims_markdown(table1_claims(results)) + "\n## Speedup\n\n" +
               series_markdown(series, "dataset, size", "%.2f", "speedup") + workers_markdown(series) +
               "\n## Load imbalance (Ma)\n\n" + series_markdown(series, "dataset, size", "%.3f", "imbalance") + "\n" +
               notes_markdown(results);
  return a;
}

ReproArtefact fig6_from_table1(const ReproContext& ctx, const ReproArtefact& table1) {
  const json& t = table1.report;
  json series = json::array();
  int largest = 0;
  for (const json& s : t["results"]["series"]) largest = std::max(largest, s["size"].get<int>());
  for (const json& s : t["results"]["series"])
    if (s["size"] == largest) series.push_back(s);
  json results = {{"figure", "fig6"},
                  {"title", "Fig. 6: time against processors at " + size_text(largest)},
                  {"series", series},
                  {"notes", t["results"]["notes"]},
                  {"derived_from", "table1.json"}};
  results["claims"] = claims_json(table1_claims(results));
  json inputs = t["inputs"];
  inputs["camera"]["sizes"] = {largest};
  ReproArtefact a = make_artefact("fig6", "Fig. 6: the " + size_text(largest) + " series of Table 1", "plot_repro.py",
                                  make_report("scaling-series", ctx.context, inputs, results));
  a.markdown = "# Fig. 6: time against processors at " + size_text(largest) + "\n\n" + side_by_side_markdown(series) +
               "\nEach cell: the paper's time / ours (ours / paper's); * simulated.\n\n" +
               claims_markdown(table1_claims(results)) + "\n## Speedup\n\n" +
               series_markdown(series, "dataset", "%.2f", "speedup") + "\nThe " + size_text(largest) +
               " rows of Table 1 (table1.json).\n";
  return a;
}

const Experiment& table1_experiment() {
  static const Experiment e{"table1", "Table 1: rendering times of SPX..SPX3 against processors, averaged over views about y", {}, 25, 1400,
                            [](ReproContext& ctx, const FinishedExperiments&) -> ExperimentOutput {
                              return {run_table1(ctx), {}};
                            },
                            table1_claims};
  return e;
}

const Experiment& fig6_experiment() {
  static const Experiment e{"fig6", "Fig. 6: the largest size of Table 1 as a figure", {"table1"}, 1, 1,
                            [](ReproContext& ctx, const FinishedExperiments& finished) -> ExperimentOutput {
                              return {fig6_from_table1(ctx, finished.at("table1").artefact), {}};
                            },
                            table1_claims};
  return e;
}

}  // namespace zs::reports
