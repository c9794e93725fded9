// cosk descriptors MESH [--threads N] --out FACES.csv
//
//   read_mesh -> validate_mesh -> compute_face_descriptors (SDF, CF, SC, AGD, GB) -> CSV
//
// Writes `face,sdf,cf,sc,agd,gb`, one row per face of the input file in its order, every value
// normalised to [0, 1] per shape.

#include "command.h"

#include <cosk/mesh/input_face_map.h>

#include <cosk/core/errors.h>
#include <cosk/descriptors/compute_face_descriptors.h>
#include <cosk/io/read_mesh.h>
#include <cosk/mesh/validate_mesh.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace cosk::cli {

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
        const Eigen::VectorXi rows = input_face_map(raw, mesh);  // rows in input face order

        std::ofstream out(options->out);
        if (!out) throw IoError(options->out + ": cannot open for writing");
        out << "face";
        for (const char* column : descriptor_names) out << ',' << column;
        out << '\n';
        out.precision(9);
        for (Eigen::Index f = 0; f < rows.size(); ++f) {
          out << f;
          for (int k = 0; k < descriptor_count; ++k) out << ',' << d.values(rows(f), k);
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
