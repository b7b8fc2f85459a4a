// TextScanner: a tokenizer over an in-memory text file that keeps line numbers, for the
// ASCII mesh readers; every failure becomes an InputError worded "FILE:LINE: what was wrong".
#include "datasets/text_scanner.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <system_error>
#include <utility>

#include "datasets/input_error.hpp"

namespace zs {
namespace {

inline bool is_inline_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
inline bool is_space(char c) { return c == '\n' || is_inline_space(c); }

// from_chars rejects a leading '+', which hand-written files do contain.
inline const char* skip_plus(const char* p, const char* end) {
  return (p + 1 < end && *p == '+' && ((p[1] >= '0' && p[1] <= '9') || p[1] == '.')) ? p + 1 : p;
}

// Parses one number starting at p; ok only when it ends at a separator, so "12abc" or "1.5"
// (for an integer) are rejected rather than split into two values.
template <class T>
inline bool parse_at(const char* p, const char* end, T& value, const char*& stop, std::errc& ec) {
  const auto r = std::from_chars(skip_plus(p, end), end, value);
  stop = r.ptr;
  ec = r.ec;
  return r.ec == std::errc() && (r.ptr == end || is_space(*r.ptr));
}

// The fast path: a number starting right at `pos`, consumed when it parses.
template <class T>
bool parse_here(std::string_view text, std::size_t& pos, T& value) {
  const char* stop = nullptr;
  std::errc ec{};
  if (!parse_at(text.data() + pos, text.data() + text.size(), value, stop, ec)) return false;
  pos = static_cast<std::size_t>(stop - text.data());
  return true;
}

}  // namespace

std::string escaped_for_message(std::string_view text, std::size_t max_shown, bool keep_high) {
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < max_shown; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c != 0x7f && (keep_high || c < 0x80)) {
      out += static_cast<char>(c);
    } else {
      static const char* kHex = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (text.size() > max_shown) out += "...";
  return out;
}

std::string quote_token(std::string_view tok) { return "'" + escaped_for_message(tok, 40, false) + "'"; }

TextScanner::TextScanner(std::string_view text, std::string file, bool hash_comments)
    : text_(text), file_(std::move(file)), hash_comments_(hash_comments) {}

void TextScanner::set_record(const char* noun, std::size_t index, std::size_t count) {
  noun_ = noun;
  index_ = index;
  count_ = count;
}

std::string TextScanner::record_name() const {
  if (count_ == 0) return noun_;
  return std::string(noun_) + " " + std::to_string(index_) + " of " + std::to_string(count_);
}

void TextScanner::fail(const std::string& what) const { fail_at_line(file_, line_, what); }

void TextScanner::skip_inline_space() {
  while (pos_ < text_.size() && is_inline_space(text_[pos_])) ++pos_;
}

std::string_view TextScanner::take_token() {
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
  return text_.substr(start, pos_ - start);
}

bool TextScanner::next_line() {
  // A '#' is a comment only where a line begins; after a token it is garbage for the caller.
  bool line_start = pos_ == 0 || text_[pos_ - 1] == '\n';
  while (true) {
    skip_inline_space();
    if (pos_ == text_.size()) return false;
    const char c = text_[pos_];
    if (c == '\n') {
      ++pos_;
      ++line_;
      line_start = true;
      continue;
    }
    if (hash_comments_ && c == '#' && line_start) {
      const void* nl = std::memchr(text_.data() + pos_, '\n', text_.size() - pos_);
      pos_ = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - text_.data()) : text_.size();
      continue;
    }
    return true;
  }
}

void TextScanner::begin_record() {
  if (!next_line()) fail("unexpected end of file while reading " + record_name());
}

bool TextScanner::more_on_line() {
  skip_inline_space();
  return pos_ < text_.size() && text_[pos_] != '\n';
}

void TextScanner::end_record() {
  if (more_on_line()) fail("unexpected " + quote_token(take_token()) + " after " + record_name());
}

std::string_view TextScanner::token_in_line(const char* expected) {
  skip_inline_space();
  if (pos_ == text_.size())
    fail("unexpected end of file while reading " + record_name() + " (expected " + expected + ")");
  if (text_[pos_] == '\n') fail("line ends early: expected " + std::string(expected) + " in " + record_name());
  return take_token();
}

std::int64_t TextScanner::int_in_line(const char* expected) {
  skip_inline_space();
  if (pos_ < text_.size() && text_[pos_] != '\n') {
    std::int64_t v = 0;
    if (parse_here(text_, pos_, v)) return v;
  }
  return parse_int(token_in_line(expected), expected);
}

double TextScanner::double_in_line(const char* expected) {
  skip_inline_space();
  if (pos_ < text_.size() && text_[pos_] != '\n') {
    double v = 0;
    if (parse_here(text_, pos_, v)) return v;
  }
  return parse_double(token_in_line(expected), expected);
}

std::string_view TextScanner::token(const char* expected) {
  if (!next_line()) fail("unexpected end of file while reading " + record_name() + " (expected " + expected + ")");
  return take_token();
}

std::int64_t TextScanner::next_int(const char* expected) {
  if (next_line()) {
    std::int64_t v = 0;
    if (parse_here(text_, pos_, v)) return v;
  }
  return parse_int(token(expected), expected);
}

double TextScanner::next_double(const char* expected) {
  if (next_line()) {
    double v = 0;
    if (parse_here(text_, pos_, v)) return v;
  }
  return parse_double(token(expected), expected);
}

void TextScanner::expect_end() {
  if (next_line()) fail("unexpected content after the last record: " + quote_token(take_token()));
}

std::string_view TextScanner::rest_of_line() {
  const std::size_t start = pos_;
  const void* nl = std::memchr(text_.data() + pos_, '\n', text_.size() - pos_);
  std::size_t end = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - text_.data()) : text_.size();
  pos_ = end;
  if (nl) {
    ++pos_;
    ++line_;
  }
  if (end > start && text_[end - 1] == '\r') --end;
  return text_.substr(start, end - start);
}

void TextScanner::finish_line() {
  skip_inline_space();
  if (pos_ == text_.size()) return;
  if (text_[pos_] != '\n') fail("unexpected " + quote_token(take_token()) + " after " + record_name());
  ++pos_;
  ++line_;
}

namespace {

// A whole token as one number, or the scanner's error saying why not.
template <class T>
T parse_whole(const TextScanner& scanner, std::string_view tok, const char* expected) {
  T v{};
  const char* stop = nullptr;
  std::errc ec{};
  if (parse_at(tok.data(), tok.data() + tok.size(), v, stop, ec) && stop == tok.data() + tok.size()) return v;
  if (ec == std::errc::result_out_of_range)
    scanner.fail(std::string(expected) + " " + quote_token(tok) + " is out of range in " + scanner.record_name());
  scanner.fail("expected " + std::string(expected) + ", got " + quote_token(tok) + " in " + scanner.record_name());
}

}  // namespace

std::int64_t TextScanner::parse_int(std::string_view tok, const char* expected) const {
  return parse_whole<std::int64_t>(*this, tok, expected);
}

double TextScanner::parse_double(std::string_view tok, const char* expected) const {
  return parse_whole<double>(*this, tok, expected);
}

void TextScanner::seek_forward(std::size_t offset) {
  offset = std::min(offset, text_.size());
  if (offset <= pos_) return;
  line_ += static_cast<std::size_t>(std::count(text_.begin() + static_cast<std::ptrdiff_t>(pos_),
                                               text_.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
  pos_ = offset;
}

}  // namespace zs
