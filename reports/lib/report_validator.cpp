// validate_report: the schema of reports/README.md written out as checks — required keys and
// their types, per kind. Hand-written so the tests need no schema library and messages name paths.
#include <algorithm>

#include "reports/lib/record_paths.hpp"
#include "reports/lib/report_schema.hpp"
#include "zsweep/policy/scheduler_kind.hpp"
#include "zsweep/sweep/sweep_counts.hpp"

namespace zs::reports {
namespace {

using nlohmann::json;

enum class Type { Object, Array, String, Number, Integer, Boolean, NumberOrInf, NumberOrNull, IntegerOrNull, StringOrNull, BooleanOrNull };

const char* type_word(Type t) {
  switch (t) {
    case Type::Object: return "object";
    case Type::Array: return "array";
    case Type::String: return "string";
    case Type::Number: return "number";
    case Type::Integer: return "integer";
    case Type::Boolean: return "boolean";
    case Type::NumberOrInf: return "number or \"inf\"";
    case Type::NumberOrNull: return "number or null";
    case Type::IntegerOrNull: return "integer or null";
    case Type::StringOrNull: return "string or null";
    case Type::BooleanOrNull: return "boolean or null";
  }
  return "?";
}

bool has_type(const json& v, Type t) {
  switch (t) {
    case Type::Object: return v.is_object();
    case Type::Array: return v.is_array();
    case Type::String: return v.is_string();
    case Type::Number: return v.is_number();
    case Type::Integer: return v.is_number_integer();
    case Type::Boolean: return v.is_boolean();
    case Type::NumberOrInf: return v.is_number() || (v.is_string() && v.get<std::string>() == "inf");
    case Type::NumberOrNull: return v.is_number() || v.is_null();
    case Type::IntegerOrNull: return v.is_number_integer() || v.is_null();
    case Type::StringOrNull: return v.is_string() || v.is_null();
    case Type::BooleanOrNull: return v.is_boolean() || v.is_null();
  }
  return false;
}

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

class Checker {
 public:
  std::vector<std::string> problems;

  // obj[key] when present with the right type; otherwise a problem naming path.key.
  const json* field(const json& obj, const std::string& path, const std::string& key, Type t, bool required = true) {
    const std::string at = join(path, key);
    const auto it = obj.find(key);
    if (it == obj.end()) {
      if (required) problems.push_back(at + ": missing (expected " + type_word(t) + ")");
      return nullptr;
    }
    if (!has_type(*it, t)) {
      problems.push_back(at + ": expected " + type_word(t) + ", got " + it->type_name());
      return nullptr;
    }
    return &*it;
  }

  void fields(const json& obj, const std::string& path, std::initializer_list<const char*> keys, Type t) {
    for (const char* k : keys) field(obj, path, k, t);
  }

  void number_array(const json& obj, const std::string& path, const std::string& key) {
    const json* a = field(obj, path, key, Type::Array);
    if (!a) return;
    for (std::size_t i = 0; i < a->size(); ++i)
      if (!(*a)[i].is_number())
        problems.push_back(join(path, key) + "[" + std::to_string(i) + "]: expected number, got " + (*a)[i].type_name());
  }

  // An array whose elements are objects, each checked by `check(element, element_path)`.
  template <class Check>
  void objects(const json& obj, const std::string& path, const std::string& key, Check check) {
    const json* a = field(obj, path, key, Type::Array);
    if (!a) return;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string at = join(path, key) + "[" + std::to_string(i) + "]";
      if (!(*a)[i].is_object()) problems.push_back(at + ": expected object, got " + (*a)[i].type_name());
      else check((*a)[i], at);
    }
  }

  void one_of(const json& obj, const std::string& path, const std::string& key, const std::vector<std::string>& valid) {
    const json* v = field(obj, path, key, Type::String);
    if (!v || std::find(valid.begin(), valid.end(), v->get<std::string>()) != valid.end()) return;
    std::string list;
    for (const auto& s : valid) list += (list.empty() ? "" : ", ") + s;
    problems.push_back(join(path, key) + ": '" + v->get<std::string>() + "' is not one of " + list);
  }

  void error_block(const json& e, const std::string& at) {
    field(e, at, "reference", Type::String);
    fields(e, at, {"max_abs", "rmse"}, Type::Number);
    field(e, at, "psnr", Type::NumberOrInf);
    fields(e, at, {"pixels_over_1_255", "non_finite"}, Type::Integer);
  }


  void sim_params(const json& results, const std::string& at) {
    if (const json* p = field(results, at, "params", Type::Object)) {
      fields(*p, at + ".params", {"grab_s", "steal_s"}, Type::Number);
      field(*p, at + ".params", "seed", Type::Integer);
      if (p->contains("speed")) number_array(*p, at + ".params", "speed");
    }
  }

  // The sweep's counts, by SweepCounts' one field list.
  void sweep_counts(const json& c, const std::string& at) {
    for_each_sweep_count([&](const char* name, auto, CountMerge) { field(c, at, name, Type::Integer); });
  }

  void frame(const json& r, const std::string& at) {
    if (const json* t = field(r, at, "totals", Type::Object)) {
      const std::string tp = at + ".totals";
      fields(*t, tp, {"setup_s", "cull_s", "sweep_s", "composite_s", "total_s", "load_imbalance"}, Type::Number);
      fields(*t, tp, {"threads", "peak_live_entries", "peak_list_bytes", "empty_faces"}, Type::Integer);
      number_array(*t, tp, "worker_busy_s");
      sweep_counts(*t, tp);
    }
    if (r.contains("tiles"))
      objects(r, at, "tiles", [&](const json& t, const std::string& p) {
        if (const json* rect = field(t, p, "rect", Type::Array)) {
          const bool ok = rect->size() == 4 &&
                          std::all_of(rect->begin(), rect->end(), [](const json& v) { return v.is_number_integer(); });
          if (!ok) problems.push_back(p + ".rect: expected [x0, y0, x1, y1] integers");
        }
        fields(t, p, {"worker", "candidate_faces"}, Type::Integer);
        fields(t, p, {"start_s", "end_s", "cpu_s", "composite_s"}, Type::Number);
        sweep_counts(t, p);
      });
    if (const json* e = field(r, at, "error", Type::Object, false)) error_block(*e, at + ".error");
  }

  void scaling(const json& r, const std::string& at) {
    field(r, at, "t1_s", Type::Number);
    objects(r, at, "points", [&](const json& p, const std::string& pp) {
      field(p, pp, "processors", Type::Integer);
      fields(p, pp, {"time_s", "speedup", "efficiency", "imbalance"}, Type::Number);
      one_of(p, pp, "source", {"measured", "simulated"});
      field(p, pp, "paper_time_s", Type::NumberOrNull, false);
    });
  }

  void dataset_sizes(const json& r, const std::string& at) {
    objects(r, at, "rows", [&](const json& row, const std::string& rp) {
      fields(row, rp, {"role", "dataset", "how"}, Type::String);
      field(row, rp, "stand_in", Type::Boolean);
      fields(row, rp, {"vertices", "cells"}, Type::Integer);
      field(row, rp, "paper_vertices_k", Type::NumberOrNull);
      field(row, rp, "paper_cells_k", Type::NumberOrNull);
      fields(row, rp, {"paper_vertices_printed", "paper_cells_printed"}, Type::String);
    });
  }

  void scaling_series(const json& r, const std::string& at) {
    field(r, at, "figure", Type::String);
    objects(r, at, "series", [&](const json& s, const std::string& sp) {
      fields(s, sp, {"label", "dataset", "tiling"}, Type::String);
      one_of(s, sp, "scheduler", scheduler_names());
      field(s, sp, "stand_in", Type::Boolean);
      fields(s, sp, {"size", "samples"}, Type::Integer);
      scaling(s, sp);
    });
  }

  void policy_comparison(const json& r, const std::string& at) {
    objects(r, at, "rows", [&](const json& row, const std::string& rp) {
      fields(row, rp, {"dataset", "tiling", "allocator"}, Type::String);
      one_of(row, rp, "scheduler", scheduler_names());
      field(row, rp, "threads", Type::Integer);
      fields(row, rp, {"time_s", "imbalance"}, Type::Number);
      field(row, rp, "image_identical", Type::Boolean);
    });
  }

  void adaptive_check(const json& r, const std::string& at) {
    field(r, at, "tolerance", Type::Number);
    field(r, at, "all_won", Type::Boolean);
    objects(r, at, "cases", [&](const json& c, const std::string& cp) {
      field(c, cp, "dataset", Type::String);
      fields(c, cp, {"size", "wins", "strict_wins", "count"}, Type::Integer);
      objects(c, cp, "tilings", [&](const json& t, const std::string& tp) {
        field(t, tp, "tiling", Type::String);
        fields(t, tp, {"work_s", "max_repeat_spread"}, Type::Number);
      });
    });
  }

  void speed_table(const json& r, const std::string& at) {
    fields(r, at, {"runs", "repeat"}, Type::Integer);
    objects(r, at, "binaries", [&](const json& b, const std::string& bp) {
      fields(b, bp, {"label", "path", "revision"}, Type::String);
    });
    objects(r, at, "rows", [&](const json& row, const std::string& rp) {
      fields(row, rp, {"case", "binary", "image_hash"}, Type::String);
      number_array(row, rp, "runs_s");
      fields(row, rp, {"median_s", "ratio_to_first"}, Type::Number);
      field(row, rp, "same_image_as_first", Type::Boolean);
    });
  }

  void repro(const json& r, const std::string& at) {
    one_of(r, at, "mode", {"quick", "full"});
    field(r, at, "stand_ins", Type::Boolean);
    field(r, at, "wall_s", Type::Number);
    objects(r, at, "artefacts", [&](const json& a, const std::string& ap) {
      fields(a, ap, {"experiment", "kind", "json", "markdown", "plot_command"}, Type::String);
      field(a, ap, "png", Type::StringOrNull);
    });
  }

  void simulation(const json& r, const std::string& at) {
    sim_params(r, at);
    field(r, at, "tile_count", Type::Integer);
    field(r, at, "work_s", Type::Number);
    objects(r, at, "points", [&](const json& p, const std::string& pp) {
      one_of(p, pp, "scheduler", scheduler_names());
      field(p, pp, "processors", Type::Integer);
      fields(p, pp, {"makespan_s", "speedup", "efficiency", "imbalance"}, Type::Number);
      number_array(p, pp, "busy_s");
    });
  }

  void simulator_check(const json& r, const std::string& at) {
    sim_params(r, at);
    objects(r, at, "checks", [&](const json& c, const std::string& cp) {
      one_of(c, cp, "scheduler", scheduler_names());
      field(c, cp, "processors", Type::Integer);
      fields(c, cp,
             {"sequential_s", "measured_one_thread_s", "predicted_s", "measured_s", "relative_error", "predicted_imbalance",
              "measured_imbalance"},
             Type::Number);
    });
  }

  void optics(const json& r, const std::string& at) {
    objects(r, at, "rows", [&](const json& row, const std::string& rp) {
      field(row, rp, "integrator", Type::String);
      field(row, rp, "time_s", Type::Number);
      if (const json* e = field(row, rp, "error", Type::Object)) error_block(*e, rp + ".error");
    });
  }

  void distributed_frame(const json& r, const std::string& at) {
    field(r, at, "ranks", Type::Integer);
    number_array(r, at, "threads_per_rank");
    one_of(r, at, "scheduler", scheduler_names());
    one_of(r, at, "transfer", {"isend", "gather"});
    one_of(r, at, "mesh_from", {"each", "root"});
    fields(r, at, {"mesh_s", "scene_setup_s", "frame_s"}, Type::Number);
    fields(r, at, {"frames", "tiles"}, Type::Integer);
    number_array(r, at, "frame_s_all");
    if (const json* b = field(r, at, "balance", Type::Object))
      fields(*b, at + ".balance",
             {"rank_imbalance", "thread_imbalance", "max_rank_thread_imbalance", "communication_s", "communication_share",
              "waiting_s", "waiting_share"},
             Type::Number);
    objects(r, at, "per_rank", [&](const json& p, const std::string& pp) {
      field(p, pp, "host", Type::String);
      fields(p, pp, {"rank", "threads", "tiles", "grabs", "remote_ops", "steals", "failed_steals", "bytes_sent",
                     "messages_sent", "tiles_received"},
             Type::Integer);
      fields(p, pp, {"busy_s", "thread_imbalance", "setup_s", "cull_s", "sweep_s", "local_done_s", "done_s", "grab_s",
                     "send_s", "receive_s", "communication_s", "wait_s"},
             Type::Number);
      number_array(p, pp, "thread_busy_s");
    });
    objects(r, at, "hosts", [&](const json& h, const std::string& hp) {
      field(h, hp, "host", Type::String);
      field(h, hp, "ranks", Type::Integer);
      fields(h, hp, {"wall_s", "ranks_cores"}, Type::Number);
      field(h, hp, "others_cores", Type::NumberOrNull);
    });
  }

  // zsweep-mpi render-bricks: the sort-last frame of k-d bricks.
  void brick_frame(const json& r, const std::string& at) {
    field(r, at, "ranks", Type::Integer);
    fields(r, at, {"decomposition", "compositing"}, Type::String);
    fields(r, at, {"mesh_s", "scene_setup_s", "frame_s"}, Type::Number);
    field(r, at, "compositing_bytes", Type::Integer);
    if (const json* b = field(r, at, "balance", Type::Object))
      fields(*b, at + ".balance",
             {"cell_imbalance", "render_imbalance", "max_render_s", "max_compositing_s", "max_peak_rss_bytes"},
             Type::Number);
    objects(r, at, "per_rank", [&](const json& p, const std::string& pp) {
      fields(p, pp, {"rank", "cells", "vertices", "bytes_sent", "messages_sent", "peak_rss_bytes"}, Type::Integer);
      fields(p, pp, {"clip_s", "render_s", "exchange_s", "composite_s", "gather_s"}, Type::Number);
    });
    if (r.contains("prediction"))
      fields(r["prediction"], at + ".prediction", {"frame_s", "compositing_s", "gather_s", "over_s_per_pixel"},
             Type::Number);
  }

  void network_model(const json& m, const std::string& at) {
    fields(m, at, {"counter_local_s", "counter_remote_s", "counter_service_s", "latency_s", "bandwidth_bytes_per_s"},
           Type::Number);
    field(m, at, "source", Type::String);
  }

  void network_model_record(const json& r, const std::string& at) {
    field(r, at, "ranks", Type::Integer);
    field(r, at, "host", Type::String);
    if (const json* c = field(r, at, "counter", Type::Object)) {
      fields(*c, at + ".counter", {"local_s", "remote_s", "service_s"}, Type::Number);
      number_array(*c, at + ".counter", "contended_per_rank_s");
    }
    objects(r, at, "messages", [&](const json& m, const std::string& mp) {
      field(m, mp, "bytes", Type::Integer);
      field(m, mp, "one_way_s", Type::Number);
    });
    if (const json* m = field(r, at, "model", Type::Object)) network_model(*m, at + ".model");
    field(r, at, "fit_max_relative_residual", Type::Number);
  }

  void distributed_check(const json& r, const std::string& at) {
    if (const json* m = field(r, at, "model", Type::Object)) network_model(*m, at + ".model");
    if (const json* t = field(r, at, "trace", Type::Object)) {
      fields(*t, at + ".trace", {"tiles", "frames"}, Type::Integer);
      fields(*t, at + ".trace", {"work_s", "setup_s", "setup_serial_fraction", "one_thread_frame_s"}, Type::Number);
    }
    one_of(r, at, "scheduler", scheduler_names());
    one_of(r, at, "transfer", {"isend", "gather"});
    // Null exactly when nothing was checked: "every check within" is no claim about zero checks.
    if (const json* w = field(r, at, "checks_within_15_percent", Type::BooleanOrNull)) {
      const json* checks = r.contains("checks") && r["checks"].is_array() ? &r["checks"] : nullptr;
      if (checks && checks->empty() != w->is_null())
        problems.push_back(join(at, "checks_within_15_percent") +
                           (checks->empty() ? ": a boolean with no checks (null expected)" : ": null with checks made"));
    }
    objects(r, at, "checks", [&](const json& c, const std::string& cp) {
      field(c, cp, "record", Type::String);
      fields(c, cp, {"ranks", "threads"}, Type::Integer);
      one_of(c, cp, "scheduler", scheduler_names());
      one_of(c, cp, "transfer", {"isend", "gather"});
      fields(c, cp, {"measured_s", "predicted_s", "relative_error", "measured_communication_share"}, Type::Number);
      field(c, cp, "others_cores", Type::NumberOrNull);
    });
    objects(r, at, "predictions", [&](const json& p, const std::string& pp) {
      fields(p, pp, {"ranks", "threads", "ranks_per_node", "cores_per_node"}, Type::Integer);
      fields(p, pp, {"frame_s", "setup_s", "sweep_s", "transfer_tail_s", "counter_wait_s", "bytes_to_root", "speedup",
                     "efficiency"},
             Type::Number);
    });
  }

  void cache_profile(const json& r, const std::string& at) {
    objects(r, at, "rows", [&](const json& row, const std::string& rp) {
      field(row, rp, "tiling", Type::String);
      field(row, rp, "time_s", Type::Number);
      field(row, rp, "l2_miss_rate", Type::NumberOrNull);
      // Fig. 3's TLB column (records from before it have none).
      field(row, rp, "tlb_misses", Type::NumberOrNull, false);
      field(row, rp, "tlb_misses_per_tile", Type::NumberOrNull, false);
    });
    if (const json* t = field(r, at, "tlb", Type::Object, false)) {
      const std::string tp = at + ".tlb";
      const json* available = field(*t, tp, "available", Type::Boolean);
      field(*t, tp, "reason", Type::String);
      if (available && available->get<bool>()) {
        fields(*t, tp, {"label", "source", "geometry"}, Type::String);
        field(*t, tp, "size", Type::Integer);
        fields(*t, tp, {"runs", "ratio", "geometries"}, Type::Object);
        if (const json* paper = field(*t, tp, "paper", Type::Object)) field(*paper, tp + ".paper", "factor", Type::Number);
      }
    }
  }

  // zsweep_cachesim: each run's native times, and its simulated caches and/or TLBs per geometry.
  void cache_simulation(const json& r, const std::string& at) {
    field(r, at, "tool", Type::String);
    field(r, at, "simulated_region", Type::String);
    field(r, at, "geometries", Type::Object);
    field(r, at, "tlb_geometries", Type::Object, false);
    field(r, at, "summary", Type::Array);
    objects(r, at, "runs", [&](const json& run, const std::string& rp) {
      fields(run, rp, {"run", "algorithm"}, Type::String);
      field(run, rp, "tiling", Type::StringOrNull);
      fields(run, rp, {"image_hash", "tiles"}, Type::Integer);
      if (const json* n = field(run, rp, "native", Type::Object)) field(*n, rp + ".native", "median_total_s", Type::Number);
      for (const char* block : {"simulated", "simulated_tlb"})
        if (const json* sim = field(run, rp, block, Type::Object, false))
          for (const auto& [name, g] : sim->items()) {
            const std::string gp = rp + "." + block + "." + name;
            if (!g.is_object()) {
              problems.push_back(gp + ": expected object, got " + g.type_name());
              continue;
            }
            const json* available = field(g, gp, "available", Type::Boolean);
            field(g, gp, "source", Type::String);
            if (available && !available->get<bool>()) field(g, gp, "reason", Type::String);
            if (available && available->get<bool>() && std::string(block) == "simulated_tlb") {
              field(g, gp, "tlb_data_misses", Type::Integer);
              field(g, gp, "tiles", Type::Object);
            }
          }
    });
  }
};

}  // namespace

std::vector<std::string> validate_report(const json& report) {
  Checker c;
  if (!report.is_object()) return {"(root): expected object, got " + std::string(report.type_name())};
  if (const json* v = c.field(report, "", "schema_version", Type::Integer); v && *v != kSchemaVersion)
    c.problems.push_back("schema_version: expected " + std::to_string(kSchemaVersion) + ", got " + v->dump());
  if (const json* ctx = c.field(report, "", "context", Type::Object)) {
    c.fields(*ctx, "context", {"generator", "created_utc", "command"}, Type::String);
    if (const json* b = c.field(*ctx, "context", "build", Type::Object)) {
      c.fields(*b, "context.build", {"revision", "compiler", "flags", "build_type", "tbb_version"}, Type::String);
      c.field(*b, "context.build", "dirty", Type::Boolean);
      c.field(*b, "context.build", "dirty_paths", Type::Array);
    }
    if (const json* m = c.field(*ctx, "context", "machine", Type::Object)) {
      c.field(*m, "context.machine", "cores", Type::Integer);
      c.field(*m, "context.machine", "cpu_model", Type::String);
      c.field(*m, "context.machine", "pmu", Type::Boolean);
      c.field(*m, "context.machine", "counter_sources", Type::Array);
    }
    if (const auto it = ctx->find("load"); it == ctx->end()) c.problems.push_back("context.load: missing (expected object or null)");
    else if (!it->is_null() && !it->is_object())
      c.problems.push_back(std::string("context.load: expected object or null, got ") + it->type_name());
    else if (!it->is_null()) {
      for (const char* w : {"before", "during"}) {
        const auto win = it->find(w);
        if (win == it->end() || win->is_null()) continue;  // nothing timed, or nothing sampled
        const std::string wp = std::string("context.load.") + w;
        if (!win->is_object()) c.problems.push_back(wp + ": expected object or null, got " + win->type_name());
        else {
          c.field(*win, wp, "wall_s", Type::Number);
          c.field(*win, wp, "others_cores", Type::NumberOrNull);
        }
      }
    }
  }
  if (const json* in = c.field(report, "", "inputs", Type::Object)) {
    c.field(*in, "inputs", "dataset", Type::String);
    c.field(*in, "inputs", "camera", Type::Object);
    c.field(*in, "inputs", "options", Type::Object);
  }
  if (const json* k = c.field(report, "", "counters", Type::Object)) {
    // Why counters are off is required; counters that ran need no reason.
    const json* available = c.field(*k, "counters", "available", Type::Boolean);
    if (!available || !available->get<bool>() || k->contains("reason")) c.field(*k, "counters", "reason", Type::String);
  }
  const json* results = c.field(report, "", "results", Type::Object);
  const auto before = c.problems.size();
  c.one_of(report, "", "kind", report_kinds());
  const json* kind = c.problems.size() == before ? &report.at("kind") : nullptr;
  if (results && kind) {
    const std::string k = kind->get<std::string>();
    if (k == "frame") c.frame(*results, "results");
    else if (k == "scaling") c.scaling(*results, "results");
    else if (k == "simulation") c.simulation(*results, "results");
    else if (k == "simulator-check") c.simulator_check(*results, "results");
    else if (k == "optics") c.optics(*results, "results");
    else if (k == "cache-profile") c.cache_profile(*results, "results");
    else if (k == "dataset-sizes") c.dataset_sizes(*results, "results");
    else if (k == "scaling-series") c.scaling_series(*results, "results");
    else if (k == "policy-comparison") c.policy_comparison(*results, "results");
    else if (k == "adaptive-check") c.adaptive_check(*results, "results");
    else if (k == "repro") c.repro(*results, "results");
    else if (k == "distributed-frame") c.distributed_frame(*results, "results");
    else if (k == "network-model") c.network_model_record(*results, "results");
    else if (k == "distributed-check") c.distributed_check(*results, "results");
    else if (k == "brick-frame") c.brick_frame(*results, "results");
    else if (k == "speed-table") c.speed_table(*results, "results");
    else if (k == "cache-simulation") c.cache_simulation(*results, "results");
    if (results->contains("claims"))
      c.objects(*results, "results", "claims", [&](const json& cl, const std::string& cp) {
        c.fields(cl, cp, {"id", "statement", "paper"}, Type::String);
        c.one_of(cl, cp, "status", {"holds", "not reproduced here", "not measured"});
        c.field(cl, cp, "by_construction", Type::Boolean);
        c.field(cl, cp, "evidence", Type::Object, false);
      });
  }
  if (const auto p = find_absolute_path(report)) c.problems.push_back(*p + " is an absolute path (records name no place on the machine that wrote them)");
  return c.problems;
}

}  // namespace zs::reports
