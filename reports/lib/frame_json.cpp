#include "reports/lib/frame_json.hpp"

#include <cmath>
#include "reports/lib/report_blocks.hpp"

namespace zs::reports {

nlohmann::json options_json(const RenderOptions& o) {
  return {{"algorithm", algorithm_name(o.algorithm)},
          {"culling", culling_name(o.culling)},
          {"tiling", o.algorithm == Algorithm::Original ? "1x1" : o.tiling.name()},
          {"scheduler", scheduler_name(o.scheduler)},
          {"threads", o.threads},
          {"allocator", allocator_name(o.allocator)},
          {"composite_trigger", o.trigger.name()},
          {"early_termination", o.early_termination},
          {"optics", o.optics.name()},
          {"empty_space", o.skip_empty_space ? "skip" : "keep"}};
}

static nlohmann::json counts_json(const SweepCounts& c) {
  nlohmann::json j = nlohmann::json::object();
  for_each_sweep_count([&](const char* name, auto field, CountMerge) { j[name] = c.*field; });
  return j;
}

nlohmann::json frame_totals_json(const FrameStats& s) {
  nlohmann::json j = counts_json(s.counts);
  j["setup_s"] = s.setup_s;
  j["empty_space_s"] = s.empty_space_s;
  j["view_setup_s"] = s.view_setup_s;
  j["cull_s"] = s.cull_s;
  j["sweep_s"] = s.sweep_s;
  j["composite_s"] = s.composite_s;
  j["total_s"] = s.total_s;
  j["peak_live_entries"] = s.peak_live_entries;
  j["peak_list_bytes"] = s.peak_list_bytes;
  j["empty_faces"] = s.empty_faces;
  j["cells_skipped"] = s.cells_skipped;
  j["cells_merged"] = s.cells_merged;
  j["faces_skipped"] = s.faces_skipped;
  j["optics"] = {{"integrator", s.optics.spec.name()},
                 {"automatic", s.optics.automatic},
                 {"error_bound", std::isfinite(s.optics.error_bound) ? nlohmann::json(s.optics.error_bound) : nlohmann::json()},
                 {"reason", s.optics.reason},
                 {"tf_knots_given", s.optics.tf_knots_given},
                 {"tf_knots", s.optics.tf_knots}};
  j["threads"] = s.threads;
  j["worker_busy_s"] = s.worker_busy_s;
  j["load_imbalance"] = load_imbalance(s.worker_busy_s);
  return j;
}

nlohmann::json tiles_json(const std::vector<TileRecord>& tiles) {
  nlohmann::json a = nlohmann::json::array();
  for (const TileRecord& t : tiles) {
    nlohmann::json j = counts_json(t.counts);
    j["rect"] = {t.rect.x0, t.rect.y0, t.rect.x1, t.rect.y1};
    j["worker"] = t.worker;
    j["start_s"] = t.start_s;
    j["end_s"] = t.end_s;
    j["cpu_s"] = t.cpu_s;
    j["composite_s"] = t.composite_s;
    j["candidate_faces"] = t.candidate_faces;
    a.push_back(std::move(j));
  }
  return a;
}

std::vector<TileRecord> tiles_from_json(const nlohmann::json& tiles) {
  std::vector<TileRecord> out;
  for (const nlohmann::json& j : tiles) {
    TileRecord t;
    for_each_sweep_count([&](const char* name, auto field, CountMerge) { j.at(name).get_to(t.counts.*field); });
    const nlohmann::json& rect = j.at("rect");
    t.rect = {rect.at(0).get<int>(), rect.at(1).get<int>(), rect.at(2).get<int>(), rect.at(3).get<int>()};
    t.worker = j.at("worker").get<int>();
    t.start_s = j.at("start_s").get<double>();
    t.end_s = j.at("end_s").get<double>();
    t.cpu_s = j.at("cpu_s").get<double>();
    t.composite_s = j.at("composite_s").get<double>();
    t.candidate_faces = j.at("candidate_faces").get<std::uint64_t>();
    out.push_back(t);
  }
  return out;
}

nlohmann::json frame_results(const Frame& frame, const ImageError* error, bool with_tiles) {
  nlohmann::json r = {{"totals", frame_totals_json(frame.stats)}};
  if (with_tiles) r["tiles"] = tiles_json(frame.tiles);
  if (error) r["error"] = error_json(*error);
  return r;
}

}  // namespace zs::reports
