// STL reader, ascii ("solid ... facet normal ... outer loop / vertex x y z / endloop / endfacet
// ... endsolid") and binary (80-byte header, uint32 count, 50 bytes per triangle, little
// endian). Binary when the size is exactly 84 + 50 * count, else ascii when the text starts with
// "solid". The triangle soup is welded where corner coordinates are exactly equal; vertices are
// numbered in order of first appearance.

#include "io/detail/mesh_reader.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <numeric>

namespace cosk::io_detail {

namespace {

/// Welds exactly equal corners (9 doubles per triangle) into `soup`.
Mesh weld(const std::vector<double>& corners, const Context& ctx) {
  const std::size_t n = corners.size() / 3;
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  auto key = [&](std::uint32_t i) {
    return std::array<double, 3>{corners[3 * i], corners[3 * i + 1], corners[3 * i + 2]};
  };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const auto ka = key(a), kb = key(b);
    return ka != kb ? ka < kb : a < b;
  });
  // Representative = first appearance of each distinct position.
  std::vector<std::uint32_t> rep(n);
  for (std::size_t i = 0; i < n; ++i)
    rep[order[i]] = (i > 0 && key(order[i]) == key(order[i - 1])) ? rep[order[i - 1]] : order[i];
  std::vector<int> id(n, -1);
  Soup soup;
  for (std::size_t i = 0; i < n; ++i) {
    if (id[rep[i]] < 0) {
      id[rep[i]] = static_cast<int>(soup.vertex_count());
      add_vertex(soup, ctx, 0, corners[3 * i], corners[3 * i + 1], corners[3 * i + 2]);
    }
  }
  soup.tri.reserve(n);
  for (std::size_t i = 0; i < n; ++i) soup.tri.push_back(id[rep[i]]);
  return finish(soup, ctx);
}

void add_corner(std::vector<double>& corners, const Context& ctx, std::int64_t line, std::int64_t facet,
                double x, double y, double z) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    ctx.fail_line(line, "facet " + std::to_string(facet) + " has a NaN or infinite coordinate");
  corners.insert(corners.end(), {x, y, z});
}

Mesh read_ascii(std::string_view text, const Context& ctx) {
  require_text(text, ctx, "STL");
  Lines lines(text);
  std::vector<double> corners;  // 9 per triangle
  std::vector<double> polygon;  // corners of the current facet
  std::int64_t facets = 0;
  enum class State { outside, solid, facet, loop } state = State::outside;
  std::string_view line, key, token;
  std::string lowered;
  while (lines.next(line)) {
    const std::int64_t number = lines.number();
    Tokens t(line);
    if (!t.next(key)) continue;
    if (key.size() <= 8) {  // keywords are case-insensitive ("FACET NORMAL" is common)
      lowered.assign(key);
      for (char& ch : lowered) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      key = lowered;
    }
    auto expect = [&](State s, const char* what) {
      if (state != s) ctx.fail_line(number, std::string("unexpected '") + what + "' in ascii STL");
    };
    if (key == "solid") {
      expect(State::outside, "solid");
      state = State::solid;
    } else if (key == "facet") {
      expect(State::solid, "facet");
      state = State::facet;
      polygon.clear();
    } else if (key == "outer") {
      expect(State::facet, "outer loop");
      state = State::loop;
    } else if (key == "vertex") {
      expect(State::loop, "vertex");
      double xyz[3];
      for (double& c : xyz)
        if (!t.next(token) || !parse_double(token, c))
          ctx.fail_line(number, "bad vertex in facet " + std::to_string(facets));
      polygon.insert(polygon.end(), xyz, xyz + 3);
      if (polygon.size() > text.size()) ctx.fail_line(number, "facet too large");
    } else if (key == "endloop") {
      expect(State::loop, "endloop");
      state = State::facet;
    } else if (key == "endfacet") {
      expect(State::facet, "endfacet");
      const std::size_t k = polygon.size() / 3;
      if (k < 3)
        ctx.fail_line(number, "facet " + std::to_string(facets) + " has " + std::to_string(k) +
                                  " vertices (at least 3 needed)");
      if (static_cast<std::int64_t>(corners.size() / 9 + k - 2) > ctx.params.max_faces)
        ctx.fail("more than " + std::to_string(ctx.params.max_faces) + " triangles (limit max_faces)");
      for (std::size_t j = 1; j + 1 < k; ++j)
        for (std::size_t c : {std::size_t{0}, j, j + 1})
          add_corner(corners, ctx, number, facets, polygon[3 * c], polygon[3 * c + 1], polygon[3 * c + 2]);
      ++facets;
      state = State::solid;
    } else if (key == "endsolid") {
      expect(State::solid, "endsolid");
      state = State::outside;
    } else {
      ctx.fail_line(number, "unexpected " + quote(key) + " in ascii STL");
    }
  }
  if (state != State::outside) ctx.fail("truncated: the ascii STL ends before 'endsolid'");
  if (corners.empty()) ctx.fail("no faces (the STL has no facets)");
  return weld(corners, ctx);
}

float read_float(const char* p) {
  unsigned char b[4];
  std::memcpy(b, p, 4);
  if constexpr (std::endian::native == std::endian::big) {
    std::swap(b[0], b[3]);
    std::swap(b[1], b[2]);
  }
  float v;
  std::memcpy(&v, b, 4);
  return v;
}

std::uint32_t read_u32(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

}  // namespace

Mesh read_stl(std::string_view bytes, const Context& ctx) {
  const std::uint64_t size = bytes.size();
  const std::uint64_t count = size >= 84 ? read_u32(bytes.data() + 80) : 0;
  const bool binary_size = size >= 84 && 84 + 50 * count == size;
  if (!binary_size) {
    std::string_view text = skip_bom(bytes);
    while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
    auto is_text = [](std::string_view s) {
      return std::all_of(s.begin(), s.end(), [](char ch) {
        const auto c = static_cast<unsigned char>(ch);
        return c >= 0x20 ? c != 0x7f : is_space(ch);
      });
    };
    std::string start(text.substr(0, 5));
    for (char& ch : start) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    const bool solid = start == "solid";
    if (solid && is_text(text)) return read_ascii(text, ctx);
    if (!solid && is_text(bytes.substr(0, 84)))
      ctx.fail("not an STL file: text that does not start with 'solid'");
    if (size < 84)
      ctx.fail("truncated: " + std::to_string(size) +
               " bytes, shorter than the 84-byte binary STL header (and not ascii 'solid')");
    if (static_cast<std::int64_t>(count) > ctx.params.max_faces)
      ctx.fail("binary STL header declares " + std::to_string(count) +
               " triangles, more than the limit of " + std::to_string(ctx.params.max_faces));
    ctx.fail(std::string(84 + 50 * count > size ? "truncated" : "counts do not match") +
             ": the binary STL header declares " + std::to_string(count) + " triangles (" +
             std::to_string(84 + 50 * count) + " bytes) but the file has " + std::to_string(size) +
             " bytes");
  }
  if (count == 0) ctx.fail("no faces (the binary STL declares 0 triangles)");
  if (static_cast<std::int64_t>(count) > ctx.params.max_faces)
    ctx.fail("binary STL header declares " + std::to_string(count) +
             " triangles, more than the limit of " + std::to_string(ctx.params.max_faces));
  std::vector<double> corners;
  corners.reserve(9 * count);
  for (std::uint64_t f = 0; f < count; ++f) {
    const char* record = bytes.data() + 84 + 50 * f;
    for (int c = 0; c < 3; ++c) {
      const char* p = record + 12 + 12 * c;
      add_corner(corners, ctx, 0, static_cast<std::int64_t>(f), read_float(p), read_float(p + 4),
                 read_float(p + 8));
    }
  }
  return weld(corners, ctx);
}

}  // namespace cosk::io_detail
