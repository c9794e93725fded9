#pragma once
/// \file
/// Reading triangle meshes from OFF, OBJ, PLY and STL files with our own strict readers.

#include <cosk/core/types.h>

#include <cstdint>
#include <filesystem>

namespace cosk {

/// Limits that keep `read_mesh` from allocating from absurd or hostile files.
struct ReadMeshParams {
  std::int64_t max_faces = 10'000'000;     ///< triangles after triangulation (count); more throws
  std::int64_t max_vertices = 10'000'000;  ///< vertices (count); more throws
  std::int64_t max_file_bytes = std::int64_t{1} << 30;  ///< file size (bytes); larger throws
};

/// Reads a triangle mesh from `path`; the format is chosen by the extension (case-insensitive):
/// `.off` (OFF, COFF, NOFF, CNOFF, STOFF ascii), `.obj` (Wavefront OBJ: `v` and `f` records, 1-based
/// and negative relative indices, `v/vt/vn` corners), `.ply` (ascii, binary_little_endian and
/// binary_big_endian; `vertex` element with `x y z`, `face` element with a `vertex_indices` or
/// `vertex_index` list; other elements and properties are skipped), `.stl` (ascii and binary,
/// told apart by the binary size rule `84 + 50 * count` and the leading `solid`; the corners of
/// the triangle soup are welded where their coordinates are exactly equal).
///
/// Polygons with more than three corners are triangulated as a fan from their first corner
/// (exact for convex polygons; a non-convex polygon may give overlapping triangles). A UTF-8 BOM,
/// CRLF or CR line ends, tabs and `#` comments (OFF, OBJ) are accepted. Extra per-vertex values
/// (colours, normals, texture coordinates) are ignored. No repair is done here: see
/// `validate_mesh`.
///
/// Header counts are checked against the file size and the limits in `params` before anything is
/// allocated from them; the file is read whole only after its size was checked.
///
/// \param path    a regular file
/// \param params  size limits
/// \return `#V x 3` positions and `#F x 3` zero-based triangles, in file order (fan triangles of
///         a polygon are consecutive)
/// \throws InvalidInput whose message starts with the file name, for: a missing file, a folder or
///         another non-regular file, an unknown extension, an empty or truncated file, header
///         counts that are absurd or do not match the content, binary bytes in a text format,
///         unparsable numbers, NaN or infinite coordinates, out-of-range, zero (OBJ) or negative
///         indices, faces with fewer than three corners, no vertices, no faces, limits exceeded.
/// \throws IoError when an existing regular file cannot be read (permissions, device errors).
Mesh read_mesh(const std::filesystem::path& path, const ReadMeshParams& params = {});

}  // namespace cosk
