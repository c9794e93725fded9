#include "support/test_data.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <sstream>
#include <system_error>

namespace fs = std::filesystem;

namespace cosk::test {

std::optional<fs::path> shared_data_dir() {
  // COSK_SHARED_DATA overrides the location (e.g. from a git worktree not beside shared/).
  if (const char* env = std::getenv("COSK_SHARED_DATA"); env && *env && fs::is_directory(env))
    return fs::path(env);
  const fs::path dir = fs::path(COSK_SOURCE_DIR).parent_path() / "shared" / "data";
  if (fs::is_directory(dir)) return dir;
  return std::nullopt;
}

std::optional<fs::path> psb_category(const std::string& category) {
  const auto data = shared_data_dir();
  if (!data) return std::nullopt;
  const fs::path archive = *data / "psb" / (category + ".tar.gz");
  if (!fs::exists(archive)) return std::nullopt;
  const fs::path root = fs::path(COSK_BINARY_DIR) / "data" / "psb";
  const fs::path target = root / category;
  if (fs::is_directory(target / "off")) return target;
  // Unpack into a private folder, then rename: concurrent test processes never see half a tree.
  std::random_device entropy;
  const fs::path staging = root / (".staging-" + category + "-" + std::to_string(entropy()));
  fs::create_directories(staging);
  const std::string command =
      "tar -xzf '" + archive.string() + "' -C '" + staging.string() + "'";
  if (std::system(command.c_str()) != 0) {
    fs::remove_all(staging);
    return std::nullopt;
  }
  std::error_code ec;
  fs::rename(staging / category, target, ec);  // fails harmlessly if another process won
  fs::remove_all(staging);
  if (fs::is_directory(target / "off")) return target;
  return std::nullopt;
}

std::optional<std::vector<fs::path>> psb_meshes(const std::string& category,
                                                const std::vector<int>& ids) {
  const auto dir = psb_category(category);
  if (!dir) return std::nullopt;
  std::vector<fs::path> paths;
  for (int id : ids) paths.push_back(*dir / "off" / (std::to_string(id) + ".off"));
  return paths;
}

fs::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "scratch";
  for (char& c : name)
    if (c == '/') c = '_';
  const fs::path dir = fs::path(COSK_BINARY_DIR) / "scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace cosk::test
