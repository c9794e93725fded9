#include <cosk/io/write_mesh.h>

#include "io/detail/text_output.h"

#include <cosk/core/errors.h>

#include <cmath>
#include <string>

namespace cosk {

namespace {

// Rejects what no reader could make sense of: non-finite coordinates, indices out of range.
void check_mesh(const std::filesystem::path& path, const Mesh& mesh) {
  const std::string name = path.string();
  if (!mesh.V.allFinite())
    throw InvalidInput(with_context(name, "cannot write a mesh with non-finite coordinates"));
  if (mesh.F.size() > 0 && (mesh.F.minCoeff() < 0 || mesh.F.maxCoeff() >= mesh.V.rows()))
    throw InvalidInput(with_context(name, "cannot write a mesh with face indices outside [0, " +
                                              std::to_string(mesh.V.rows()) + ")"));
}

void append_vertices(std::string& out, const Mesh& mesh) {
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    detail::append_number(out, mesh.V(v, 0));
    out += ' ';
    detail::append_number(out, mesh.V(v, 1));
    out += ' ';
    detail::append_number(out, mesh.V(v, 2));
    out += '\n';
  }
}

// "3 a b c": face f as OFF and ASCII PLY write it (without the line end).
void append_triangle(std::string& out, const Mesh& mesh, Eigen::Index f) {
  out += "3 ";
  detail::append_number(out, mesh.F(f, 0));
  out += ' ';
  detail::append_number(out, mesh.F(f, 1));
  out += ' ';
  detail::append_number(out, mesh.F(f, 2));
}

}  // namespace

void write_off(const std::filesystem::path& path, const Mesh& mesh) {
  check_mesh(path, mesh);
  std::string out = "OFF\n";
  out.reserve(static_cast<size_t>(mesh.V.rows() * 60 + mesh.F.rows() * 24 + 32));
  detail::append_number(out, mesh.V.rows());
  out += ' ';
  detail::append_number(out, mesh.F.rows());
  out += " 0\n";
  append_vertices(out, mesh);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    append_triangle(out, mesh, f);
    out += '\n';
  }
  detail::write_file(path, out);
}

void write_ply(const std::filesystem::path& path, const Mesh& mesh,
               const std::optional<FaceColors>& face_colors) {
  check_mesh(path, mesh);
  if (face_colors && face_colors->rows() != mesh.F.rows())
    throw InvalidInput(with_context(path.string(),
                                    "face_colors has " + std::to_string(face_colors->rows()) +
                                        " rows for " + std::to_string(mesh.F.rows()) + " faces"));
  std::string out = "ply\nformat ascii 1.0\ncomment written by cosk\nelement vertex ";
  out.reserve(static_cast<size_t>(mesh.V.rows() * 60 + mesh.F.rows() * 36 + 256));
  detail::append_number(out, mesh.V.rows());
  out += "\nproperty double x\nproperty double y\nproperty double z\nelement face ";
  detail::append_number(out, mesh.F.rows());
  out += "\nproperty list uchar int vertex_indices\n";
  if (face_colors) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "end_header\n";
  append_vertices(out, mesh);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    append_triangle(out, mesh, f);
    if (face_colors)
      for (int c = 0; c < 3; ++c) {
        out += ' ';
        detail::append_number(out, static_cast<int>((*face_colors)(f, c)));
      }
    out += '\n';
  }
  detail::write_file(path, out);
}

}  // namespace cosk
