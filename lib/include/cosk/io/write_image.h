#pragma once
/// \file
/// Image output: PNG (libpng) to a file or to memory, a PNG data URI for HTML, and SVG.
///
/// The SVG is a raster SVG: one `<image>` element holding the PNG as a data URI, sized to the
/// image (a vector SVG of a 20k-face mesh would be tens of MB; the raster keeps files small and
/// opens in every browser and vector editor).

#include <cosk/core/types.h>

#include <filesystem>
#include <string>

namespace cosk {

/// PNG bytes of `image` (8-bit RGB, zlib level 9, no interlace, no timestamp: deterministic).
/// \throws InvalidInput when the image is empty or its buffer is not `width * height * 3`;
///         IoError when libpng fails.
std::string encode_png(const Image& image);

/// `data:image/png;base64,...` of `encode_png(image)`. \throws as `encode_png`.
std::string png_data_uri(const Image& image);

/// Writes `encode_png(image)` to `path`. \throws as `encode_png`; IoError naming the file when
/// it cannot be written.
void write_png(const std::filesystem::path& path, const Image& image);

/// The SVG document for `image` (see the file comment). \throws as `encode_png`.
std::string svg_document(const Image& image);

/// Writes `svg_document(image)` to `path`. \throws as `write_png`.
void write_svg(const std::filesystem::path& path, const Image& image);

}  // namespace cosk
