// cosk info MESH: reads a mesh, prints its counts and measures, validates it.
//
//   read_mesh -> mesh_info (raw counts) -> validate_mesh -> mesh_info (clean mesh) -> stdout
//
// Exit 0 when the mesh is valid (the printed numbers are those of the cleaned mesh, plus a
// "repaired:" line when faces or vertices were dropped or added), 3 when it
// cannot be read or is invalid: the numbers of the raw mesh (when it could be read) go to stdout
// and one line naming the file and the defect to stderr.

#include "command.h"

#include <cosk/core/errors.h>
#include <cosk/io/read_mesh.h>
#include <cosk/mesh/mesh_info.h>
#include <cosk/mesh/validate_mesh.h>
#include <cosk/mesh/validate_mesh_mapped.h>

#include <cstdio>
#include <iostream>
#include <string>

namespace cosk::cli {

namespace {

std::string number(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

void print(const std::string& file, const MeshInfo& info, bool valid) {
  auto yes_no = [](bool b) { return b ? "yes" : "no"; };
  std::cout << "file: " << file << '\n'
            << "valid: " << yes_no(valid) << '\n'
            << "vertices: " << info.vertices << '\n'
            << "faces: " << info.faces << '\n'
            << "edges: " << info.edges << '\n'
            << "components: " << info.components << '\n'
            << "genus: " << (info.genus >= 0 ? std::to_string(info.genus) : std::string("undefined")) << '\n'
            << "euler characteristic: " << info.euler_characteristic << '\n'
            << "closed: " << yes_no(info.closed) << '\n'
            << "boundary edges: " << info.boundary_edges << '\n'
            << "non-manifold edges: " << info.non_manifold_edges << '\n'
            << "non-manifold vertices: " << info.non_manifold_vertices << '\n'
            << "degenerate faces: " << info.degenerate_faces << '\n'
            << "duplicate faces: " << info.duplicate_faces << '\n'
            << "unused vertices: " << info.unused_vertices << '\n';
  if (!info.bbox.isEmpty()) {
    const auto& lo = info.bbox.min();
    const auto& hi = info.bbox.max();
    std::cout << "bbox min: " << number(lo.x()) << ' ' << number(lo.y()) << ' ' << number(lo.z()) << '\n'
              << "bbox max: " << number(hi.x()) << ' ' << number(hi.y()) << ' ' << number(hi.z()) << '\n';
  }
  std::cout << "area: " << number(info.area) << '\n' << "volume: " << number(info.volume) << '\n';
}

}  // namespace

void register_info(CLI::App& app, Action& selected) {
  auto* sub = app.add_subcommand("info", "print a mesh's counts, genus, closedness, bbox, area, volume");
  auto file = std::make_shared<std::string>();
  auto threads = std::make_shared<int>(0);
  sub->add_option("MESH", *file, "mesh file (.off, .obj, .ply, .stl)")->required();
  add_threads_option(*sub, *threads);
  sub->callback([&selected, file, threads] {
    selected = [file, threads] {
      return with_threads(*threads, [&] {
        const Mesh raw = read_mesh(*file);  // InvalidInput -> exit 3 in main
        const std::string name = std::filesystem::path(*file).filename().string();
        try {
          const ValidatedMesh clean = validate_mesh_mapped(raw, name);
          print(*file, mesh_info(clean.mesh), true);
          const auto added = (clean.face_source.array() < 0).count();
          const auto kept = clean.face_source.size() - added;
          const auto new_vertices = (clean.vertex_source.array() < 0).count();
          const auto kept_vertices = clean.vertex_source.size() - new_vertices;
          if (kept != raw.F.rows() || added > 0 || kept_vertices != raw.V.rows())
            std::cout << "repaired: " << raw.F.rows() - kept << " faces dropped, " << added
                      << " faces added, " << raw.V.rows() - kept_vertices << " vertices dropped or merged\n";
          return static_cast<int>(ExitCode::ok);
        } catch (const InvalidInput& e) {
          print(*file, mesh_info(raw), false);
          std::cout.flush();
          std::cerr << "cosk: " << e.what() << '\n';
          return static_cast<int>(ExitCode::invalid_input);
        }
      });
    };
  });
}

}  // namespace cosk::cli
