#include "cli/common/render_option_args.hpp"

namespace zs::cli {

void declare_render_option_args(Args& args, const char* scheduler_help) {
  args.option("algorithm", "A", "original|tiled", "tiled")
      .option("culling", "C", "tiled culling: bins (screen bins per frame) or octree (view-independent face octree)", "bins")
      .option("tiling", "T", "XxY (e.g. 16x16, 1x1), adaptive or adaptive:SHARE (max share of the estimated cost per tile)", "16x16")
      .option("scheduler", "S", scheduler_help, "dynamic")
      .option("threads", "N", "worker threads, or all (every hardware thread; the stats record the number)", "all")
      .option("allocator", "A", "pixel-list blocks: heap|pool|arena|tbb", "pool")
      .option("composite", "WHEN", "compositing trigger: target-z|every:N|end", "target-z")
      .option("optics", "NAME",
              "segment integrator: auto (per scene, the fastest whose error bound is <= 1/255)|constant|taylor[:STEPS]|"
              "linear-exact|preintegrated[:TABLE]|quadrature[:POINTS]",
              "auto")
      .option("empty-space", "MODE", "skip (cells the transfer function makes invisible are not rendered, and faces inside a region of constant emission without absorption are not projected) or keep", "skip")
      .option("early-termination", "EPS", "stop a ray once its opacity reaches 1 - EPS (0: never)", "0");
}

RenderOptions render_options_from_args(const Args& args) {
  RenderOptions o;
  o.algorithm = parse_algorithm(args.str("algorithm"));
  o.culling = parse_culling(args.str("culling"));
  o.tiling = TilingSpec::parse(args.str("tiling"));
  o.scheduler = parse_scheduler(args.str("scheduler"));
  o.threads = threads_arg(args);
  o.allocator = parse_allocator(args.str("allocator"));
  o.trigger = CompositeTrigger::parse(args.str("composite"));
  o.optics = OpticsSpec::parse(args.str("optics"));
  const std::string empty_space = args.str("empty-space");
  if (empty_space != "skip" && empty_space != "keep")
    throw UsageError(args.program() + " " + args.command() + ": --empty-space must be skip or keep, got '" + empty_space + "'");
  o.skip_empty_space = empty_space == "skip";
  o.early_termination = args.number("early-termination");
  if (!(o.early_termination >= 0 && o.early_termination < 1))
    throw UsageError(args.program() + " " + args.command() + ": --early-termination must be in [0, 1)");
  return o;
}

}  // namespace zs::cli
