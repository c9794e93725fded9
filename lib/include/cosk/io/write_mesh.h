#pragma once
/// \file
/// Mesh writers: OFF and ascii PLY (optionally with per-face colours). Output is deterministic:
/// coordinates are written in the shortest form that reads back to the same double
/// (`std::to_chars`), so the same mesh always gives the same bytes and round-trips exactly.

#include <cosk/core/types.h>

#include <Eigen/Core>

#include <filesystem>
#include <optional>

namespace cosk {

/// `#F x 3` red, green, blue per face, 0..255.
using FaceColors = Eigen::Matrix<unsigned char, Eigen::Dynamic, 3>;

/// Writes `mesh` as an OFF file (`OFF`, `#V #F 0`, one `x y z` line per vertex, one `3 a b c`
/// line per face, 0-based indices, `\n` line ends).
/// \param path file to create or overwrite; its folder must exist.
/// \throws InvalidInput naming the file when a coordinate is not finite or an index is out of
///         range; IoError naming the file when it cannot be written.
void write_off(const std::filesystem::path& path, const Mesh& mesh);

/// Writes `mesh` as an ascii PLY (`element vertex` with double x y z, `element face` with
/// `vertex_indices` and, when `face_colors` is given, uchar red green blue per face); opens in
/// MeshLab.
/// \param face_colors `#F x 3` colour of every face, or nothing.
/// \throws InvalidInput naming the file when a coordinate is not finite, an index is out of
///         range, or `face_colors` does not have one row per face; IoError naming the file when
///         it cannot be written.
void write_ply(const std::filesystem::path& path, const Mesh& mesh,
               const std::optional<FaceColors>& face_colors = {});

}  // namespace cosk
