#pragma once
/// \file
/// On-disk cache of a shape's per-shape results (everything before the family barrier), so a
/// re-run of the same family, e.g. with another number of parts C, skips straight to clustering.
///
/// An entry is `DIR/<key>.coskcache`, where the key hashes the mesh file's bytes and every
/// parameter that affects the per-shape stages (reading, validation, skeleton method and its
/// parameters, resampling, descriptors, histograms), plus `PipelineParams::cache_tag` and the
/// entry format version. Parts, seed, clustering, pruning and segmentation parameters are not
/// in the key: changing them reuses the entries. Entries store the doubles bit for bit, so a run
/// from the cache gives the same files as a run without it.
///
/// The cache assumes the default per-shape steps. A pipeline with its own steps (another
/// skeletoniser, say) must set `cache_tag` to something that names them, or leave the cache off.

#include <cosk/pipeline/family_result.h>
#include <cosk/pipeline/pipeline_params.h>

#include <filesystem>
#include <optional>
#include <string>

namespace cosk {

/// What the cache keeps of a shape: enough to join the family barrier and, after it, to reload
/// the mesh from its file.
struct CachedShape {
  int vertices = 0;            ///< of the validated mesh
  int faces = 0;               ///< of the validated mesh
  Eigen::VectorXi input_face;  ///< `#F_input` validated face of every input face
  Skeleton skeleton;           ///< resampled skeleton with vertex_to_node and face_to_edge
  EdgeHistograms histograms;   ///< per skeleton edge
};

/// The cache key (16 hex digits) of `mesh_file` under `params`.
/// \throws IoError when the file cannot be read.
std::string shape_cache_key(const std::filesystem::path& mesh_file, const PipelineParams& params);

/// The entry `key` of the cache in `dir`, or nothing when there is none or it is unreadable,
/// truncated or inconsistent (a damaged entry is a miss, never an error).
std::optional<CachedShape> read_cached_shape(const std::filesystem::path& dir, const std::string& key);

/// Stores `shape`'s per-shape results (skeleton, histograms, counts, input_face) as entry `key`
/// in `dir` (created if needed). Written to a temporary file and renamed, so concurrent writers
/// (threads, MPI ranks) and interrupted runs never leave a partial entry.
/// \throws IoError when the entry cannot be written; InvalidInput when the shape lacks them.
void write_cached_shape(const std::filesystem::path& dir, const std::string& key,
                        const ShapeOutcome& shape);

/// `shape_cache_key` when `params.cache_dir` is set and the file is readable, else "" (no cache
/// for this shape: its read stage then reports the file).
std::string cache_key_or_empty(const std::filesystem::path& mesh_file, const PipelineParams& params);

/// `write_cached_shape`, false instead of an IoError (a cache that cannot be written only costs
/// the next run its time).
bool store_in_cache(const std::filesystem::path& dir, const std::string& key, const ShapeOutcome& shape);

/// Fills `shape` (counts, input_face, skeleton, histograms) from a cache entry.
void restore_cached_shape(ShapeOutcome& shape, CachedShape cached);

}  // namespace cosk
