// Builds a JsonNode tree from nlohmann's SAX events, reading the line of each event from an
// input iterator that counts the bytes the lexer has consumed.
#include "datasets/json_with_lines.hpp"

#include <algorithm>
#include <cstdint>
#include <iterator>

#include <nlohmann/json.hpp>

#include "datasets/input_error.hpp"
#include "datasets/text_scanner.hpp"

namespace zs {
namespace {

constexpr std::size_t kMaxNesting = 256;

// A char iterator that publishes how far the lexer has read: the SAX callbacks get no
// positions, but each fires right after its token is read.
class CountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator(const char* at, const char* base, std::size_t* consumed) : at_(at), base_(base), consumed_(consumed) {}
  reference operator*() const { return *at_; }
  CountingIterator& operator++() {
    ++at_;
    *consumed_ = static_cast<std::size_t>(at_ - base_);
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const CountingIterator& o) const { return at_ == o.at_; }
  bool operator!=(const CountingIterator& o) const { return at_ != o.at_; }

 private:
  const char* at_;
  const char* base_;
  std::size_t* consumed_;
};

class TreeBuilder {
 public:
  TreeBuilder(const std::string& path, const std::string& text) : path_(path), text_(text) {}

  std::size_t* consumed() { return &consumed_; }
  JsonNode take() { return std::move(root_); }

  bool null() { return add(leaf(JsonNode::Kind::Null)); }
  bool boolean(bool v) {
    JsonNode n = leaf(JsonNode::Kind::Boolean);
    n.boolean = v;
    return add(std::move(n));
  }
  bool number_integer(std::int64_t v) { return number(static_cast<double>(v)); }
  bool number_unsigned(std::uint64_t v) { return number(static_cast<double>(v)); }
  bool number_float(double v, const std::string&) { return number(v); }
  bool string(std::string& v) {
    JsonNode n = leaf(JsonNode::Kind::String);
    n.text = v;
    return add(std::move(n));
  }
  bool binary(nlohmann::json::binary_t&) { return false; }  // JSON text has no binary values
  bool start_object(std::size_t) { return open(JsonNode::Kind::Object); }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(JsonNode::Kind::Array); }
  bool end_array() { return close(); }
  bool key(std::string& k) {
    Level& top = stack_.back();
    for (const auto& [name, value] : top.node.members)
      if (name == k)
        fail_at_line(path_, line(),
                     "duplicate key \"" + json_text_for_message(k) + "\" (first on line " + std::to_string(value.line) +
                         ")");
    top.key = k;  // a copy: k is the lexer's own buffer
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
    std::string what = ex.what();
    // Drop nlohmann's "[json.exception.parse_error.101] " tag: the user needs the sentence.
    if (const auto close = what.find("] "); what.rfind("[json.exception", 0) == 0 && close != std::string::npos)
      what = what.substr(close + 2);
    consumed_ = std::max<std::size_t>(position, 1);
    fail_at_line(path_, line(), "JSON syntax error: " + what);
  }

 private:
  struct Level {
    JsonNode node;
    std::string key;  // of the member being read, in an object
  };

  // The line of the last byte read; a number's lookahead byte (maybe a newline) is the last
  // one read after a number, so the count stops before it.
  std::size_t line() {
    const std::size_t upto = consumed_ > 0 ? std::min(consumed_ - 1, text_.size()) : 0;
    if (upto < counted_to_) counted_to_ = 0, lines_ = 1;  // parse_error may step back one byte
    lines_ += static_cast<std::size_t>(std::count(text_.begin() + counted_to_, text_.begin() + upto, '\n'));
    counted_to_ = upto;
    return lines_;
  }
  JsonNode leaf(JsonNode::Kind kind) {
    JsonNode n;
    n.kind = kind;
    n.line = line();
    return n;
  }
  bool number(double v) {
    JsonNode n = leaf(JsonNode::Kind::Number);
    n.number = v;
    return add(std::move(n));
  }
  bool open(JsonNode::Kind kind) {
    if (stack_.size() >= kMaxNesting)
      fail_at_line(path_, line(), "JSON nested deeper than " + std::to_string(kMaxNesting) + " levels");
    stack_.push_back({leaf(kind), {}});
    return true;
  }
  bool close() {
    JsonNode done = std::move(stack_.back().node);
    stack_.pop_back();
    return add(std::move(done));
  }
  bool add(JsonNode n) {
    if (stack_.empty()) {
      root_ = std::move(n);
      return true;
    }
    Level& top = stack_.back();
    if (top.node.kind == JsonNode::Kind::Object)
      top.node.members.push_back({std::move(top.key), std::move(n)});
    else
      top.node.items.push_back(std::move(n));
    return true;
  }

  const std::string& path_;
  const std::string& text_;
  std::size_t consumed_ = 0, counted_to_ = 0, lines_ = 1;
  std::vector<Level> stack_;
  JsonNode root_;
};

}  // namespace

std::string json_text_for_message(const std::string& text) { return escaped_for_message(text, 60, true); }

const JsonNode* JsonNode::find(const std::string& key) const {
  for (const auto& [name, value] : members)
    if (name == key) return &value;
  return nullptr;
}

const char* json_kind_name(JsonNode::Kind kind) {
  switch (kind) {
    case JsonNode::Kind::Null: return "null";
    case JsonNode::Kind::Boolean: return "a boolean";
    case JsonNode::Kind::Number: return "a number";
    case JsonNode::Kind::String: return "a string";
    case JsonNode::Kind::Array: return "an array";
    case JsonNode::Kind::Object: return "an object";
  }
  return "?";
}

JsonNode parse_json_with_lines(const std::string& path, const std::string& text) {
  TreeBuilder builder(path, text);
  const char* base = text.data();
  CountingIterator first(base, base, builder.consumed()), last(base + text.size(), base, builder.consumed());
  nlohmann::json::sax_parse(first, last, &builder);
  return builder.take();
}

}  // namespace zs
