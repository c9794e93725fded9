// OFF reader (ascii): [ST][C][N]OFF header, counts "nv nf [ne]", nv vertex lines with at least
// three coordinates, nf face lines "n i_1 ... i_n [colour]". '#' starts a comment.

#include "io/detail/mesh_reader.h"

#include <algorithm>

namespace cosk::io_detail {

namespace {

bool next_content_line(Lines& lines, std::string_view& line) {
  std::string_view raw;
  while (lines.next(raw)) {
    line = strip_comment(raw);
    if (!line.empty()) return true;
  }
  return false;
}

std::string counts_text(std::int64_t nv, std::int64_t nf) {
  return std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces";
}

}  // namespace

Mesh read_off(std::string_view bytes, const Context& ctx) {
  const std::string_view text = skip_bom(bytes);
  require_text(text, ctx, "OFF");
  Lines lines(text);
  std::string_view line;
  if (!next_content_line(lines, line)) ctx.fail("empty file (no OFF header)");

  // Header keyword, optionally followed by the counts on the same line.
  Tokens head(line);
  std::string_view keyword;
  head.next(keyword);
  std::string_view counts_line = line;
  double probe = 0.0;
  if (!parse_double(keyword, probe)) {
    if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
      ctx.fail_line(lines.number(), "not an OFF file: expected the 'OFF' header, found " + quote(keyword));
    const std::string_view prefix = keyword.substr(0, keyword.size() - 3);
    for (char c : prefix) {
      if (c == '4' || c == 'n')
        ctx.fail_line(lines.number(), "unsupported OFF variant " + quote(keyword) + " (only 3-D)");
      if (c != 'S' && c != 'T' && c != 'C' && c != 'N')
        ctx.fail_line(lines.number(), "not an OFF file: unknown header " + quote(keyword));
    }
    std::string_view rest;
    Tokens after(line.substr(static_cast<std::size_t>(keyword.data() + keyword.size() - line.data())));
    if (after.next(rest) && (rest == "BINARY" || rest == "binary"))
      ctx.fail_line(lines.number(), "binary OFF is not supported");
    counts_line = strip_comment(line.substr(static_cast<std::size_t>(keyword.data() + keyword.size() - line.data())));
    if (counts_line.empty() && !next_content_line(lines, counts_line))
      ctx.fail("truncated: the file ends after the OFF header (no counts)");
  }
  const std::int64_t counts_at = lines.number();

  Tokens counts(counts_line);
  std::int64_t value[3] = {0, 0, 0};
  int n = 0;
  std::string_view token;
  while (counts.next(token)) {
    if (n == 3) ctx.fail_line(counts_at, "bad counts line: more than 3 numbers");
    if (!parse_int64(token, value[n]))
      ctx.fail_line(counts_at, "bad count " + quote(token) + " (expected 'vertices faces edges')");
    ++n;
  }
  if (n < 2) ctx.fail_line(counts_at, "bad counts line: expected 'vertices faces edges'");
  const std::int64_t nv = value[0], nf = value[1];
  if (nv < 0 || nf < 0 || value[2] < 0)
    ctx.fail_line(counts_at, "negative count in the header");
  if (nv > ctx.params.max_vertices)
    ctx.fail("header declares " + std::to_string(nv) + " vertices, more than the limit of " +
             std::to_string(ctx.params.max_vertices));
  if (nf > ctx.params.max_faces)
    ctx.fail("header declares " + std::to_string(nf) + " faces, more than the limit of " +
             std::to_string(ctx.params.max_faces));
  if (nf == 0) ctx.fail("no faces (the header declares 0 faces)");
  if (nv == 0) ctx.fail("no vertices (the header declares 0 vertices)");
  Soup soup;
  // Reserve no more than the bytes left can hold ("0 0 0\n", "3 0 1 2\n"): a lying header
  // fails below with the exact record that is missing, without a large allocation.
  const auto left = static_cast<std::int64_t>(lines.remaining());
  soup.xyz.reserve(static_cast<std::size_t>(3 * std::min(nv, left / 6 + 1)));
  soup.tri.reserve(static_cast<std::size_t>(3 * std::min(nf, left / 8 + 1)));
  for (std::int64_t v = 0; v < nv; ++v) {
    if (!next_content_line(lines, line))
      ctx.fail("truncated: expected " + std::to_string(nv) + " vertices, found " + std::to_string(v));
    Tokens t(line);
    double xyz[3];
    for (double& c : xyz) {
      if (!t.next(token)) {
        if (lines.remaining() == 0)
          ctx.fail("truncated: the file ends inside vertex " + std::to_string(v) + " of " + std::to_string(nv));
        ctx.fail_line(lines.number(), "vertex " + std::to_string(v) + " has fewer than 3 coordinates");
      }
      if (!parse_double(token, c))
        ctx.fail_line(lines.number(), "bad coordinate " + quote(token) + " in vertex " + std::to_string(v));
    }
    add_vertex(soup, ctx, lines.number(), xyz[0], xyz[1], xyz[2]);
  }
  std::vector<int> corners;
  for (std::int64_t f = 0; f < nf; ++f) {
    if (!next_content_line(lines, line))
      ctx.fail("truncated: expected " + std::to_string(nf) + " faces, found " + std::to_string(f));
    Tokens t(line);
    std::int64_t k = 0;
    t.next(token);
    if (!parse_int64(token, k))
      ctx.fail_line(lines.number(), "bad corner count " + quote(token) + " in face " + std::to_string(f) +
                                        " (more vertices than the header declares?)");
    if (k < 3)
      ctx.fail_line(lines.number(), "face " + std::to_string(f) + " has " + std::to_string(k) +
                                        " corners (at least 3 needed)");
    if (k > static_cast<std::int64_t>(line.size()))
      ctx.fail_line(lines.number(), "face " + std::to_string(f) + " declares " + std::to_string(k) +
                                        " corners but its line is too short");
    corners.clear();
    for (std::int64_t c = 0; c < k; ++c) {
      std::int64_t index = 0;
      if (!t.next(token))
        ctx.fail_line(lines.number(), "face " + std::to_string(f) + " declares " + std::to_string(k) +
                                          " corners but lists " + std::to_string(c));
      if (!parse_int64(token, index))
        ctx.fail_line(lines.number(), "bad vertex index " + quote(token) + " in face " + std::to_string(f));
      if (index < 0)
        ctx.fail_line(lines.number(), "negative vertex index " + std::to_string(index) + " in face " +
                                          std::to_string(f));
      if (index >= nv)
        ctx.fail_line(lines.number(), "vertex index " + std::to_string(index) + " out of range [0, " +
                                          std::to_string(nv) + ") in face " + std::to_string(f));
      corners.push_back(static_cast<int>(index));
    }
    add_polygon(soup, ctx, lines.number(), corners);  // remaining tokens: a colour, ignored
  }
  if (next_content_line(lines, line))
    ctx.fail_line(lines.number(), "counts do not match: the header declares " + counts_text(nv, nf) +
                                      " but more data follows");
  return finish(soup, ctx);
}

}  // namespace cosk::io_detail
