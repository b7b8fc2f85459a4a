// The PAPI backend: one low-level event set per thread, built on that thread, keeping each
// event PAPI accepts and recording PAPI's words for each it refuses.
#include "counters/event_backend.hpp"

#if ZS_HAVE_PAPI
#include <thread>

#include <papi.h>

#include "counters/papi_library.hpp"
#endif

namespace zs::detail {
namespace {

CounterAvailability unavailable(const CounterSpec& spec, const std::string& reason) {
  CounterAvailability a;
  a.source = "papi";
  a.reason = reason;
  for (const std::string& e : spec.events) a.missing_events.emplace_back(e, reason);
  return a;
}

#if ZS_HAVE_PAPI

// PAPI keeps per-thread records; a worker thread that is about to exit should drop its own.
// The main thread (where static initialisation runs) keeps its record for the life of the process.
thread_local int live_event_sets = 0;
const std::thread::id main_thread = std::this_thread::get_id();

class PapiBackend final : public EventBackend {
 public:
  explicit PapiBackend(const CounterSpec& spec) {
    if (spec.events.empty()) {
      avail_ = unavailable(spec, "no events requested");
      return;
    }
    const PapiLibrary& lib = papi_library();
    if (!lib.ok) {
      avail_ = unavailable(spec, lib.error);
      return;
    }
    avail_.source = "papi";
    avail_.hardware_counters = lib.hardware_counters;
    if (const int rc = PAPI_create_eventset(&set_); rc != PAPI_OK) {
      avail_ = unavailable(spec, "PAPI_create_eventset: " + papi_words(rc));
      avail_.hardware_counters = lib.hardware_counters;
      set_ = PAPI_NULL;
      return;
    }
    ++live_event_sets;
    // More events than counters: multiplex from the start (the set must name its component first).
    if (lib.multiplex && lib.hardware_counters > 0 && static_cast<int>(spec.events.size()) > lib.hardware_counters)
      multiplex(lib);
    for (const std::string& name : spec.events) add(lib, name);
    if (avail_.active_events.empty()) {
      avail_.reason = !lib.cpu_disabled.empty()
                          ? lib.cpu_disabled
                          : "PAPI accepted none of the requested events (" + avail_.missing_events.front().first + ": " +
                                avail_.missing_events.front().second + ")";
      return;
    }
    // Some machines accept events but refuse to count them (perf_event_paranoid): find out now.
    if (const int rc = PAPI_start(set_); rc != PAPI_OK) {
      refuse_all("PAPI_start: " + papi_words(rc));
      return;
    }
    std::vector<long long> scratch(avail_.active_events.size());
    if (const int rc = PAPI_stop(set_, scratch.data()); rc != PAPI_OK) {
      refuse_all("PAPI_stop: " + papi_words(rc));
      return;
    }
    avail_.available = true;
  }

  ~PapiBackend() override {
    if (set_ == PAPI_NULL) return;
    if (running_) {
      std::vector<long long> scratch(avail_.active_events.size());
      PAPI_stop(set_, scratch.data());
    }
    PAPI_cleanup_eventset(set_);
    PAPI_destroy_eventset(&set_);
    if (--live_event_sets == 0 && std::this_thread::get_id() != main_thread) PAPI_unregister_thread();
  }

  const CounterAvailability& availability() const override { return avail_; }

  void start() override {
    if (!avail_.available || running_) return;
    if (const int rc = PAPI_start(set_); rc != PAPI_OK) {
      refuse_all("PAPI_start: " + papi_words(rc));
      return;
    }
    running_ = true;
  }

  CounterValues stop() override {
    if (!running_) return {};
    running_ = false;
    std::vector<long long> raw(avail_.active_events.size());
    if (const int rc = PAPI_stop(set_, raw.data()); rc != PAPI_OK) {
      refuse_all("PAPI_stop: " + papi_words(rc));
      return {};
    }
    CounterValues values;
    for (std::size_t i = 0; i < raw.size(); ++i)
      if (raw[i] >= 0) values.emplace_back(avail_.active_events[i], static_cast<std::uint64_t>(raw[i]));
    return values;
  }

 private:
  void multiplex(const PapiLibrary& lib) {
    if (multiplexed_) return;
    // An empty set is bound to no component yet, and PAPI multiplexes only a bound set.
    if (avail_.active_events.empty()) PAPI_assign_eventset_component(set_, lib.cpu_component);
    multiplexed_ = PAPI_set_multiplex(set_) == PAPI_OK;
    avail_.multiplexed = multiplexed_;
  }

  void add(const PapiLibrary& lib, const std::string& name) {
    int rc = PAPI_add_named_event(set_, name.c_str());
    if (rc == PAPI_ECNFLCT && lib.multiplex && !multiplexed_ && !avail_.active_events.empty()) {
      // Out of counters: a multiplexed set time-shares them instead.
      multiplex(lib);
      if (multiplexed_) rc = PAPI_add_named_event(set_, name.c_str());
    }
    if (rc == PAPI_OK) {
      avail_.active_events.push_back(name);
      return;
    }
    std::string why = papi_words(rc);
    if (rc == PAPI_ECMP_DISABLED && !lib.cpu_disabled.empty()) why += " (" + lib.cpu_disabled + ")";
    avail_.missing_events.emplace_back(name, why);
  }

  // Counting failed as a whole: no event can be trusted, every one is reported missing.
  void refuse_all(const std::string& why) {
    running_ = false;
    avail_.available = false;
    avail_.reason = why;
    for (const std::string& e : avail_.active_events) avail_.missing_events.emplace_back(e, why);
    avail_.active_events.clear();
  }

  CounterAvailability avail_;
  int set_ = PAPI_NULL;
  bool running_ = false, multiplexed_ = false;
};

#endif

}  // namespace

std::unique_ptr<EventBackend> make_papi_backend(const CounterSpec& spec) {
#if ZS_HAVE_PAPI
  return std::make_unique<PapiBackend>(spec);
#else
  class Unavailable final : public EventBackend {
   public:
    explicit Unavailable(const CounterSpec& spec)
        : avail_(unavailable(spec, "built without PAPI (pkg-config found no 'papi' at configure time)")) {}
    const CounterAvailability& availability() const override { return avail_; }
    void start() override {}
    CounterValues stop() override { return {}; }

   private:
    CounterAvailability avail_;
  };
  return std::make_unique<Unavailable>(spec);
#endif
}

}  // namespace zs::detail
