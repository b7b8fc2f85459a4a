// Process-wide PAPI set-up, done once whichever thread asks first (internal to counters/):
// library, thread support and multiplexing, plus the words PAPI gives for a disabled CPU component.
#pragma once
#if ZS_HAVE_PAPI

#include <string>

namespace zs::detail {

struct PapiLibrary {
  bool ok = false;
  std::string error;        // why not ok, in PAPI's words
  bool multiplex = false;   // PAPI_multiplex_init succeeded
  int cpu_component = 0;    // perf_event's index (component 0 by PAPI's convention)
  int hardware_counters = 0;  // PAPI_num_cmp_hwctrs of the CPU component (0 without a PMU)
  std::string cpu_disabled;   // "perf_event component disabled: ..." or empty when enabled
};

// Thread-safe; the first call initialises PAPI.
const PapiLibrary& papi_library();

// PAPI_strerror, never null.
std::string papi_words(int code);

}  // namespace zs::detail

#endif
