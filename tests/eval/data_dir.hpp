// Where the shared real recordings are: env FOOTNAV_DATA (the test CMake sets it).
#pragma once

#include <cstdlib>
#include <filesystem>

namespace footnav::eval::testing {

inline std::filesystem::path data_dir() {
  const char* env = std::getenv("FOOTNAV_DATA");
  return env != nullptr ? std::filesystem::path(env) : std::filesystem::path("../shared/datasets");
}

/// True when the manifest of the real recordings is there.
inline bool have_data() { return std::filesystem::exists(data_dir() / "manifest.json"); }

}  // namespace footnav::eval::testing
