// InputError: the one exception every reader throws, already worded for the user as
// "FILE:LINE: what was wrong" (or "FILE: byte N: ..." for binary formats).
#pragma once

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace zs {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A number as error messages print it: short, and enough digits to recognise the value.
inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

[[noreturn]] inline void fail_at_line(const std::string& file, std::size_t line, const std::string& what) {
  throw InputError(file + ":" + std::to_string(line) + ": " + what);
}
[[noreturn]] inline void fail_at_byte(const std::string& file, std::uint64_t offset, const std::string& what) {
  throw InputError(file + ": byte " + std::to_string(offset) + ": " + what);
}
[[noreturn]] inline void fail_file(const std::string& file, const std::string& what) {
  throw InputError(file + ": " + what);
}

}  // namespace zs
