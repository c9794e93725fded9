// The hand-written bad-input corpus in tests/data/bad: every file is rejected by read_mesh or
// validate_mesh with InvalidInput whose one-line message starts with the file name and names the
// defect. Every file of the folder must be listed here, so a new file cannot go untested.

#include <cosk/core/errors.h>
#include <cosk/io/read_mesh.h>
#include <cosk/mesh/validate_mesh.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>

namespace fs = std::filesystem;
using namespace cosk;

namespace {

fs::path bad_dir() { return fs::path(COSK_TEST_DATA_DIR) / "bad"; }

// file -> a phrase its message must contain
const std::map<std::string, std::string>& expected() {
  static const std::map<std::string, std::string> table = {
      {"all_degenerate.off", "degenerate"},
      {"bad_number.off", "bad coordinate '0x'"},
      {"empty.off", "empty file"},
      {"extra_data.off", "counts do not match"},
      {"flat_tetra.off", "encloses no volume"},
      {"float_indices.ply", "integer type"},
      {"garbage.off", "unreadable bytes"},
      {"garbage.ply", "truncated"},
      {"huge_count.off", "limit"},
      {"huge_count.ply", "absurd count"},
      {"huge_count.stl", "limit"},
      {"huge_list.ply", "too large"},
      {"index_out_of_range.obj", "out of range"},
      {"index_out_of_range.off", "out of range"},
      {"inf_vertex.obj", "NaN or infinite"},
      {"mobius.obj", "non-orientable"},
      {"nan_vertex.off", "NaN or infinite"},
      {"negative_count.off", "negative count"},
      {"negative_index.off", "negative vertex index"},
      {"no_end_header.ply", "end_header"},
      {"no_endsolid.stl", "truncated"},
      {"no_extension", "unknown extension"},
      {"no_faces.obj", "no faces"},
      {"no_faces.off", "no faces"},
      {"non_manifold_edge.off", "non-manifold: 1 edge"},
      {"non_manifold_vertex.off", "non-manifold: 1 vertex"},
      {"not_off.off", "not an OFF file"},
      {"open_box.off", "open mesh, 4 boundary edges in 1 hole"},
      {"random_bytes.ply", "not a PLY file"},
      {"relative_before_first.obj", "relative vertex index"},
      {"text.stl", "not an STL file"},
      {"truncated.off", "truncated"},
      {"truncated.stl", "truncated"},
      {"truncated_vertices.off", "truncated"},
      {"two_components.off", "2 components"},
      {"two_corner_face.off", "2 corners"},
      {"unknown.xyz", "unknown extension"},
      {"whitespace.obj", "no vertices"},
      {"zero_area.off", "zero area"},
      {"zero_index.obj", "index 0"},
  };
  return table;
}

}  // namespace

TEST(BadCorpus, EveryFileIsListed) {
  std::set<std::string> on_disk;
  for (const auto& entry : fs::directory_iterator(bad_dir())) on_disk.insert(entry.path().filename().string());
  std::set<std::string> listed;
  for (const auto& [name, phrase] : expected()) listed.insert(name);
  EXPECT_EQ(on_disk, listed);
}

TEST(BadCorpus, EveryFileIsRejectedWithItsNameAndDefect) {
  for (const auto& [name, phrase] : expected()) {
    SCOPED_TRACE(name);
    const fs::path path = bad_dir() / name;
    try {
      const Mesh mesh = read_mesh(path);
      (void)validate_mesh(mesh, path.filename().string());
      ADD_FAILURE() << name << " was accepted";
    } catch (const InvalidInput& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(name + ": ", 0), 0u) << what;
      EXPECT_NE(what.find(phrase), std::string::npos) << what << "\n  expected: " << phrase;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "wrong exception type for " << name << ": " << e.what();
    }
  }
}
