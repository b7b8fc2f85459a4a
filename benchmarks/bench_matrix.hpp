// CaseSpec: one benchmark case (dataset, size, RenderOptions) with its stable name, and the
// matrices of cases the binary registers by default and with --zs-quick.
#pragma once

#include <string>
#include <vector>

#include "bench_selection.hpp"
#include "zsweep/render/render_options.hpp"

namespace zs::bench {

struct CaseSpec {
  std::string dataset;  // registry name, e.g. "spx2", "gaussians:12"
  int size = 0;         // width = height
  RenderOptions options;

  // render/<dataset>/<size>/<algorithm>/<culling>/<tiling>/<scheduler>/<allocator>/<optics>/threads:<T>
  std::string name() const;
  // The name without "/threads:<T>": the same case at another thread count shares it.
  std::string family() const;
  int tiles_x() const;
  int tiles_y() const;
};

// The integrator part of a case name, from the options (follows when more integrators land).
std::string optics_name(const RenderOptions& options);

// Per dataset and size: `original` (threads:1), then the tiled combinations, each at every
// selected thread count in ascending order so 1-thread baselines run first.
std::vector<CaseSpec> build_matrix(const BenchSelection& selection);

}  // namespace zs::bench
