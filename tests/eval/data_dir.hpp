// Where the shared real recordings are (support/test_paths.hpp).
#pragma once

#include "test_paths.hpp"

#include <cstdlib>
#include <filesystem>

namespace footnav::eval::testing {

inline std::filesystem::path data_dir() { return footnav::test::data_dir(); }

/// True when the manifest of the real recordings is there.
inline bool have_data() { return std::filesystem::exists(data_dir() / "manifest.json"); }

}  // namespace footnav::eval::testing
