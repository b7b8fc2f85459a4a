// A parsed JSON document whose every value remembers the line it starts on, so readers of
// JSON inputs can report "FILE:LINE: path: what" (nlohmann's DOM forgets positions).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace zs {

struct JsonNode {
  enum class Kind { Null, Boolean, Number, String, Array, Object };
  Kind kind = Kind::Null;
  std::size_t line = 0;  // 1-based
  bool boolean = false;
  double number = 0;
  std::string text;                                       // String
  std::vector<JsonNode> items;                            // Array
  std::vector<std::pair<std::string, JsonNode>> members;  // Object, in file order

  // The member named `key`, or nullptr.
  const JsonNode* find(const std::string& key) const;
};

const char* json_kind_name(JsonNode::Kind kind);

// Parses `text` (the contents of `path`, named in messages). Throws InputError "path:LINE: ..."
// on a syntax error, a duplicate object key, or nesting deeper than 256 levels.
JsonNode parse_json_with_lines(const std::string& path, const std::string& text);

}  // namespace zs
