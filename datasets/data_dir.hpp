// Where the shared real datasets live: $ZS_DATA_DIR, else ../shared/datasets (from the
// working directory, then from the source tree). Never copied into the repository.
#pragma once

#include <optional>
#include <string>

namespace zs {

// The directory, or nullopt when none of the candidates exists.
std::optional<std::string> find_data_dir();
// A file inside it, or nullopt when the directory or the file is missing.
std::optional<std::string> find_data_file(const std::string& relative);
// The candidates, in order, for messages that say where we looked.
std::string data_dir_search_path();

}  // namespace zs
