// Helpers shared by the tests: locating the shared datasets loudly, scratch directories, and the
// CPUs the test may run on.
#pragma once

#include <catch2/catch.hpp>

#include <sched.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "datasets/data_dir.hpp"

namespace zs::test {

// The path of a shared dataset file. Fails the test (never skips silently) when it is missing,
// unless ZS_ALLOW_MISSING_DATA=1, in which case it warns loudly and returns "".
inline std::string shared_data(const std::string& relative) {
  if (auto p = find_data_file(relative)) return *p;
  const std::string msg = "shared dataset '" + relative + "' NOT FOUND (looked in " + data_dir_search_path() + ")";
  if (const char* allow = std::getenv("ZS_ALLOW_MISSING_DATA"); allow && std::string(allow) == "1") {
    WARN(msg);
    return {};
  }
  FAIL(msg);
  return {};
}

// A fresh empty directory under the system temp dir, unique per test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("zsweep-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The CPUs this process may run on (its affinity mask), ascending; empty if it cannot be read.
inline std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof set, &set) == 0)
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (CPU_ISSET(c, &set)) cpus.push_back(c);
  return cpus;
}

}  // namespace zs::test
