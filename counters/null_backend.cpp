// The null backend: counts nothing and says so, so callers need no special case for "off".
// Every requested event is listed as missing, with the same reason.
#include "counters/event_backend.hpp"

namespace zs::detail {
namespace {

class NullBackend final : public EventBackend {
 public:
  explicit NullBackend(const CounterSpec& spec) {
    avail_.available = false;
    avail_.source = "null";
    avail_.reason = "counters not requested (null backend)";
    for (const std::string& e : spec.events) avail_.missing_events.emplace_back(e, avail_.reason);
  }
  const CounterAvailability& availability() const override { return avail_; }
  void start() override {}
  CounterValues stop() override { return {}; }

 private:
  CounterAvailability avail_;
};

}  // namespace

std::unique_ptr<EventBackend> make_null_backend(const CounterSpec& spec) { return std::make_unique<NullBackend>(spec); }

}  // namespace zs::detail
