// cosk descriptors MESH [--threads N] --out FACES.csv
//
//   read_mesh -> validate_mesh -> compute_face_descriptors (SDF, CF, SC, AGD, GB) -> CSV
//
// Writes `face,sdf,cf,sc,agd,gb`, one row per face of the input file in its order, every value
// normalised to [0, 1] per shape.

#include "command.h"

#include <cosk/core/errors.h>
#include <cosk/descriptors/compute_face_descriptors.h>
#include <cosk/io/read_mesh.h>
#include <cosk/mesh/validate_mesh.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace cosk::cli {

namespace {

using Key = std::array<double, 9>;

/// The three corner positions of a face, sorted: identifies a face independently of vertex
/// indices and orientation.
Key face_key(const Mesh& mesh, Eigen::Index f) {
  std::array<std::array<double, 3>, 3> corners;
  for (int c = 0; c < 3; ++c)
    for (int d = 0; d < 3; ++d) corners[static_cast<size_t>(c)][static_cast<size_t>(d)] = mesh.V(mesh.F(f, c), d);
  std::sort(corners.begin(), corners.end());
  Key key;
  for (int i = 0; i < 9; ++i) key[static_cast<size_t>(i)] = corners[static_cast<size_t>(i / 3)][static_cast<size_t>(i % 3)];
  return key;
}

/// For every face of `raw`, the face of `clean` (validated) holding its values. Validation keeps
/// the face order but may drop degenerate or duplicate faces: a duplicate takes the values of
/// its kept twin, a degenerate face those of a kept face sharing one of its corners.
std::vector<Eigen::Index> raw_to_clean(const Mesh& raw, const Mesh& clean) {
  std::vector<Eigen::Index> map(static_cast<size_t>(raw.F.rows()), -1);
  if (raw.F.rows() == clean.F.rows()) {
    for (Eigen::Index f = 0; f < raw.F.rows(); ++f) map[static_cast<size_t>(f)] = f;
    return map;
  }
  std::map<Key, Eigen::Index> by_key;
  std::map<std::array<double, 3>, Eigen::Index> by_corner;
  for (Eigen::Index f = 0; f < clean.F.rows(); ++f) {
    by_key.emplace(face_key(clean, f), f);
    for (int c = 0; c < 3; ++c)
      by_corner.emplace(std::array<double, 3>{clean.V(clean.F(f, c), 0), clean.V(clean.F(f, c), 1),
                                              clean.V(clean.F(f, c), 2)},
                        f);
  }
  for (Eigen::Index f = 0; f < raw.F.rows(); ++f) {
    if (auto it = by_key.find(face_key(raw, f)); it != by_key.end()) {
      map[static_cast<size_t>(f)] = it->second;
      continue;
    }
    for (int c = 0; c < 3 && map[static_cast<size_t>(f)] < 0; ++c)
      if (auto it = by_corner.find({raw.V(raw.F(f, c), 0), raw.V(raw.F(f, c), 1),
                                    raw.V(raw.F(f, c), 2)});
          it != by_corner.end())
        map[static_cast<size_t>(f)] = it->second;
    if (map[static_cast<size_t>(f)] < 0) map[static_cast<size_t>(f)] = 0;
  }
  return map;
}

}  // namespace

void register_descriptors(CLI::App& app, Action& selected) {
  auto* sub = app.add_subcommand(
      "descriptors", "per-face descriptors (SDF, CF, SC, AGD, GB), normalised to [0, 1], as CSV");
  struct Options {
    std::string mesh, out;
    int threads = 0;
  };
  auto options = std::make_shared<Options>();
  sub->add_option("MESH", options->mesh, "input mesh (OFF, OBJ, PLY, STL)")->required();
  sub->add_option("--out", options->out, "output CSV: face,sdf,cf,sc,agd,gb")->required();
  add_threads_option(*sub, options->threads);
  sub->callback([&selected, options] {
    selected = [options] {
      return with_threads(options->threads, [&] {
        const std::filesystem::path path(options->mesh);
        const std::string name = path.filename().string();
        const Mesh raw = read_mesh(path);
        const Mesh mesh = validate_mesh(raw, name);
        const FaceDescriptors d = compute_face_descriptors(mesh, {.name = name});
        const std::vector<Eigen::Index> rows = raw_to_clean(raw, mesh);

        std::ofstream out(options->out);
        if (!out) throw IoError(options->out + ": cannot open for writing");
        out << "face";
        for (const char* column : descriptor_names) out << ',' << column;
        out << '\n';
        out.precision(9);
        for (size_t f = 0; f < rows.size(); ++f) {
          out << f;
          for (int k = 0; k < descriptor_count; ++k) out << ',' << d.values(rows[f], k);
          out << '\n';
        }
        out.close();
        if (!out) throw IoError(options->out + ": write failed");
        return static_cast<int>(ExitCode::ok);
      });
    };
  });
}

}  // namespace cosk::cli
