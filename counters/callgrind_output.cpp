// Callgrind output parsing: only header-style lines are read; cost lines are skipped, since the
// tool already summed them into `totals:`.
#include "counters/callgrind_output.hpp"

#include <charconv>
#include <stdexcept>

namespace zs {
namespace {

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    const std::size_t b = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t' && s[i] != '\r') ++i;
    if (i > b) out.push_back(s.substr(b, i - b));
  }
  return out;
}

bool starts_with(std::string_view line, std::string_view key) { return line.substr(0, key.size()) == key; }

std::vector<std::uint64_t> counts(std::string_view rest, std::size_t line_no) {
  std::vector<std::uint64_t> out;
  for (std::string_view w : words(rest)) {
    std::uint64_t v = 0;
    const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
    if (r.ec != std::errc() || r.ptr != w.data() + w.size())
      throw std::runtime_error("callgrind output line " + std::to_string(line_no) + ": '" + std::string(w) +
                               "' is not a count");
    out.push_back(v);
  }
  return out;
}

}  // namespace

std::optional<std::uint64_t> CallgrindTotals::get(std::string_view name) const {
  for (const auto& [n, v] : events)
    if (n == name) return v;
  return std::nullopt;
}

CallgrindTotals parse_callgrind_totals(std::string_view text) {
  std::vector<std::string> names;
  std::vector<std::uint64_t> totals, summary;
  bool have_totals = false, have_summary = false;
  std::size_t line_no = 0;
  auto add = [&](std::vector<std::uint64_t>& into, const std::vector<std::uint64_t>& row) {
    if (names.empty()) throw std::runtime_error("callgrind output line " + std::to_string(line_no) + ": counts before any 'events:' line");
    if (row.size() > names.size())
      throw std::runtime_error("callgrind output line " + std::to_string(line_no) + ": " + std::to_string(row.size()) +
                               " counts for " + std::to_string(names.size()) + " events");
    into.resize(names.size(), 0);
    for (std::size_t i = 0; i < row.size(); ++i) into[i] += row[i];
  };
  for (std::size_t pos = 0; pos <= text.size();) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (starts_with(line, "events:")) {
      std::vector<std::string> now;
      for (std::string_view w : words(line.substr(7))) now.emplace_back(w);
      if (now.empty()) throw std::runtime_error("callgrind output line " + std::to_string(line_no) + ": 'events:' names no events");
      if (!names.empty() && now != names)
        throw std::runtime_error("callgrind output line " + std::to_string(line_no) + ": parts disagree on their events");
      names = std::move(now);
    } else if (starts_with(line, "totals:")) {
      add(totals, counts(line.substr(7), line_no));
      have_totals = true;
    } else if (starts_with(line, "summary:")) {
      add(summary, counts(line.substr(8), line_no));
      have_summary = true;
    }
  }
  if (names.empty()) throw std::runtime_error("callgrind output has no 'events:' line");
  if (!have_totals && !have_summary) throw std::runtime_error("callgrind output has no 'totals:' or 'summary:' line");
  const std::vector<std::uint64_t>& row = have_totals ? totals : summary;
  CallgrindTotals out;
  for (std::size_t i = 0; i < names.size(); ++i) out.events.emplace_back(names[i], row[i]);
  return out;
}

MemoryCounts memory_counts_from_callgrind(const CallgrindTotals& t) {
  auto sum = [&](const char* a, const char* b) -> std::optional<std::uint64_t> {
    const auto x = t.get(a), y = t.get(b);
    if (!x || !y) return std::nullopt;
    return *x + *y;
  };
  MemoryCounts c;
  c.l1_data_misses = sum("D1mr", "D1mw");
  c.l2_data_misses = sum("DLmr", "DLmw");
  c.instructions = t.get("Ir");
  return c;
}

}  // namespace zs
