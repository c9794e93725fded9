#pragma once
/// \file
/// Princeton Segmentation Benchmark `.seg` files: one non-negative integer label per face, one
/// per line, in the mesh's face order (Chen et al., "A benchmark for 3D mesh segmentation",
/// SIGGRAPH 2009).

#include <Eigen/Core>

#include <filesystem>

namespace cosk {

struct ReadSegmentationParams {
  long long expected_faces = -1;  ///< number of labels the file must hold (faces of its mesh);
                                  ///< -1: any positive number
  int max_label = 1 << 20;        ///< labels above this are rejected as garbage (count)
};

/// Reads a `.seg` file: one integer label per line. Surrounding spaces/tabs, `\r\n` line ends,
/// a UTF-8 byte-order mark and trailing blank lines are accepted; nothing else is.
/// \returns `#F` labels, all in [0, max_label].
/// \throws InvalidInput naming the file when it is missing, a folder or unreadable, is empty,
///         holds anything but one integer per line (garbage, blank lines between labels, several
///         numbers on a line), a negative or too large label, or not `expected_faces` labels.
Eigen::VectorXi read_segmentation(const std::filesystem::path& path,
                                  const ReadSegmentationParams& params = {});

/// Writes `labels` as a `.seg` file, one label per line (`\n`), deterministic bytes.
/// \throws InvalidInput naming the file when `labels` is empty or holds a negative label;
///         IoError naming the file when it cannot be written.
void write_segmentation(const std::filesystem::path& path, const Eigen::VectorXi& labels);

}  // namespace cosk
