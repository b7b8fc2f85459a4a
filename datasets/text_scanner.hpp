// TextScanner: a tokenizer over an in-memory text file that keeps line numbers, for the
// ASCII mesh readers; every failure becomes an InputError worded "FILE:LINE: what was wrong".
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace zs {

class TextScanner {
 public:
  // With hash_comments, lines whose first non-blank character is '#' are skipped like blank
  // lines (the .off convention); VTK has no comments, so its reader turns this off.
  TextScanner(std::string_view text, std::string file, bool hash_comments);

  // Names the record being read, for messages such as "... while reading tet 17 of 12936".
  // Stores pointers and numbers only, so it can be called once per record at no real cost.
  // `noun` must outlive the scanner (a string literal).
  void set_record(const char* noun, std::size_t index, std::size_t count);
  void set_record(const char* noun) { set_record(noun, 0, 0); }

  // --- Line-oriented reading (one record per line, the .off style) ---
  // Moves to the first token of the next line that is neither blank nor a comment;
  // false at the end of the text.
  bool next_line();
  // next_line(), or throws "unexpected end of file while reading <record>".
  void begin_record();
  // Whether another token follows on the current line.
  bool more_on_line();
  // Throws "unexpected 'X' after <record>" unless the current line is exhausted.
  void end_record();
  // The next token of the current line; throws when the line (or the file) ends first.
  // `expected` words the value for the message, e.g. "a vertex index".
  std::string_view token_in_line(const char* expected);
  std::int64_t int_in_line(const char* expected);
  double double_in_line(const char* expected);

  // --- Free-form reading (tokens may wrap across lines, the VTK style) ---
  std::string_view token(const char* expected);
  std::int64_t next_int(const char* expected);
  double next_double(const char* expected);
  // Throws "unexpected content after the last record" unless only blanks (and comments) remain.
  void expect_end();
  // The rest of the current line, without its newline (and a trailing '\r'); moves past it.
  std::string_view rest_of_line();
  // Moves past the newline that ends the current line, which must hold nothing else:
  // binary blocks start right after it.
  void finish_line();

  // --- Parsing one token (throws "expected <expected>, got 'tok'") ---
  std::int64_t parse_int(std::string_view tok, const char* expected) const;
  double parse_double(std::string_view tok, const char* expected) const;

  // --- Position ---
  std::size_t line() const { return line_; }
  std::size_t offset() const { return pos_; }
  std::size_t remaining() const { return text_.size() - pos_; }
  std::string_view text() const { return text_; }
  const std::string& file() const { return file_; }
  // Jumps forward to `offset` (past a binary block), counting the newlines skipped so later
  // line numbers still match what an editor shows.
  void seek_forward(std::size_t offset);

  // "tet 17 of 12936", "header", ...
  std::string record_name() const;
  [[noreturn]] void fail(const std::string& what) const;

 private:
  void skip_inline_space();
  std::string_view take_token();

  std::string_view text_;
  std::string file_;
  bool hash_comments_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  const char* noun_ = "file";
  std::size_t index_ = 0, count_ = 0;
};

// Text as a message may show it: at most `max_shown` bytes (then "..."), control bytes and
// DEL escaped as \xNN, bytes of 0x80 and up too unless `keep_high` (UTF-8 text), so that
// binary garbage or a NUL cannot make the message unreadable or cut it short.
std::string escaped_for_message(std::string_view text, std::size_t max_shown, bool keep_high);

// Quotes a token for a message: escaped_for_message in single quotes, 40 bytes, high bytes escaped.
std::string quote_token(std::string_view tok);

}  // namespace zs
