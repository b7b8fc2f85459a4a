// The run's context for the JSON report (benchmark::AddCustomContext): revision, compiler,
// flags, build type, library versions, counter availability, cores, view and dataset hashes.
#pragma once

#include "bench_data.hpp"
#include "bench_selection.hpp"

namespace zs::bench {

// Call before RunSpecifiedBenchmarks; `cache` supplies the hashes of the datasets loaded so far.
void add_context(const BenchSelection& selection, const DatasetCache& cache);

}  // namespace zs::bench
