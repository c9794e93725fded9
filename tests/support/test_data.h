#pragma once
// Real data for tests: ../shared/data beside the repository root. Tests that need it skip with a
// clear message when it is absent (a user's clone has no shared folder); in CI it is present.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cosk::test {

/// `$COSK_SHARED_DATA` when set to a folder, else `<repo>/../shared/data` when it exists.
std::optional<std::filesystem::path> shared_data_dir();

/// Unpacks `psb/<category>.tar.gz` into the build tree once (atomically, safe under parallel
/// ctest) and returns the folder holding `off/` and `seg/`; nullopt when the data is absent.
std::optional<std::filesystem::path> psb_category(const std::string& category);

/// `<category>/off/<id>.off` for the given ids, or nullopt when the data is absent.
std::optional<std::vector<std::filesystem::path>> psb_meshes(const std::string& category,
                                                             const std::vector<int>& ids);

/// A fresh, empty temporary folder under the build tree, named after the running test.
std::filesystem::path scratch_dir();

}  // namespace cosk::test

/// Skips the current test when `optional` is empty, naming what is missing.
#define COSK_SKIP_WITHOUT(optional, what)                                                  \
  if (!(optional)) GTEST_SKIP() << "skipped: " << (what)                                   \
                                << " not found (needs ../shared/data beside the repository)"
