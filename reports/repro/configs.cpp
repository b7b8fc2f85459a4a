#include "reports/repro/configs.hpp"

#include "reports/lib/frame_disturbance.hpp"
#include "reports/lib/host_probe.hpp"
#include "zsweep/render/render_frame.hpp"

namespace zs::reports {

ConfigSet measure_configs(ReproContext& ctx, const std::string& role, int size,
                          const std::vector<std::pair<std::string, SchedulerKind>>& configs,
                          const std::vector<int>& measured, int repeats, const std::string& label) {
  ConfigSet set;
  set.role = role;
  set.size = size;
  const LoadedDataset& d = ctx.data.get(role);
  const Camera cam = repro_camera(d, single_view_spec(size));
  std::vector<std::uint64_t> first_hash(configs.size(), 0);
  for (const auto& [tiling, scheduler] : configs) set.configs.push_back({tiling, scheduler, {}, {}, true});
  for (int rep = 0; rep < repeats; ++rep)
    for (std::size_t c = 0; c < configs.size(); ++c) {
      ConfigFrames& cf = set.configs[c];
      // One timed block per configuration and repeat: every p of it under the same load.
      std::vector<double> probes;
      std::vector<Frame> frames = ctx.gate.run([&] {
        std::vector<Frame> fs;
        probes.clear();
        for (int p : measured) {
          ctx.progress.step(label + " " + cf.tiling + " " + scheduler_name(cf.scheduler) + " p=" + std::to_string(p) +
                            " repeat " + std::to_string(rep + 1) + "/" + std::to_string(repeats));
          double probe_s = 0;
          fs.push_back(probed([&] { return render_frame(d.scene, d.topo, cam, repro_options(cf.tiling, cf.scheduler, p)); },
                              probe_s));
          probes.push_back(probe_s);
        }
        return fs;
      }, OffCoreJudge{});
      for (std::size_t i = 0; i < frames.size(); ++i) {
        const std::uint64_t h = image_hash(frames[i].image);
        if (rep == 0 && i == 0) first_hash[c] = h;
        cf.images_identical &= h == first_hash[c];
        frames[i].image = Image();
        cf.frames[measured[i]].push_back(std::move(frames[i]));
        cf.host_probe_s[measured[i]].push_back(probes[i]);
      }
    }
  return set;
}

ScalingSeries config_series(const ConfigFrames& c, const std::vector<int>& processors, const SimParams& params) {
  std::vector<FrameTiming> one;
  std::map<int, std::vector<FrameTiming>> at;
  for (const auto& [p, frames] : c.frames)
    for (const Frame& f : frames) (p == 1 ? one : at[p]).push_back(frame_timing(f));
  return measure_then_simulate(one, at, processors, c.scheduler, params);
}

}  // namespace zs::reports
