#include "datasets/data_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <vector>

namespace zs {
namespace {

std::vector<std::string> candidates() {
  if (const char* env = std::getenv("ZS_DATA_DIR"); env && *env) return {env};
  std::vector<std::string> c{"../shared/datasets"};
#ifdef ZS_SOURCE_DIR
  c.push_back(std::string(ZS_SOURCE_DIR) + "/../shared/datasets");
#endif
  return c;
}

}  // namespace

std::optional<std::string> find_data_dir() {
  for (const std::string& c : candidates())
    if (std::filesystem::is_directory(c)) return c;
  return std::nullopt;
}

std::optional<std::string> find_data_file(const std::string& relative) {
  const auto dir = find_data_dir();
  if (!dir) return std::nullopt;
  const std::string path = *dir + "/" + relative;
  if (!std::filesystem::exists(path)) return std::nullopt;
  return path;
}

std::string data_dir_search_path() {
  std::string s;
  for (const std::string& c : candidates()) s += (s.empty() ? "" : ", ") + c;
  return s + (std::getenv("ZS_DATA_DIR") ? " (from ZS_DATA_DIR)" : " (set ZS_DATA_DIR to override)");
}

}  // namespace zs
