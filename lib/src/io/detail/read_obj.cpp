// Wavefront OBJ reader: 'v x y z [w | r g b]' and 'f a b c ...' with corners 'v', 'v/vt',
// 'v//vn', 'v/vt/vn'; 1-based indices, negative ones relative to the vertices read so far.
// Other records (vt, vn, g, o, s, usemtl, mtllib, l, p, ...) are ignored. A trailing '\'
// continues a line.

#include "io/detail/mesh_reader.h"

#include <string>

namespace cosk::io_detail {

Mesh read_obj(std::string_view bytes, const Context& ctx) {
  const std::string_view text = skip_bom(bytes);
  require_text(text, ctx, "OBJ");
  Lines lines(text);
  Soup soup;
  std::vector<std::int64_t> raw;  // face corners as written, resolved after all vertices
  std::vector<std::int64_t> raw_line;
  std::vector<std::size_t> raw_start;
  std::string joined;
  std::int64_t triangles = 0;
  std::string_view line;
  while (lines.next(line)) {
    const std::int64_t number = lines.number();
    line = strip_comment(line);
    if (!line.empty() && line.back() == '\\') {  // continuation lines
      joined.assign(line.substr(0, line.size() - 1));
      std::string_view more;
      while (lines.next(more)) {
        more = strip_comment(more);
        const bool again = !more.empty() && more.back() == '\\';
        joined += ' ';
        joined += again ? more.substr(0, more.size() - 1) : more;
        if (!again) break;
      }
      line = joined;
    }
    Tokens t(line);
    std::string_view key;
    if (!t.next(key)) continue;
    std::string_view token;
    if (key == "v") {
      double xyz[3];
      for (double& c : xyz) {
        if (!t.next(token))
          ctx.fail_line(number, "vertex " + std::to_string(soup.vertex_count()) +
                                    " has fewer than 3 coordinates");
        if (!parse_double(token, c))
          ctx.fail_line(number, "bad coordinate " + quote(token) + " in vertex " +
                                    std::to_string(soup.vertex_count()));
      }
      add_vertex(soup, ctx, number, xyz[0], xyz[1], xyz[2]);
    } else if (key == "f" || key == "fo") {
      const std::size_t start = raw.size();
      while (t.next(token)) {
        const std::string_view index_text = token.substr(0, token.find('/'));
        std::int64_t index = 0;
        if (!parse_int64(index_text, index))
          ctx.fail_line(number, "bad face corner " + quote(token));
        if (index == 0) ctx.fail_line(number, "vertex index 0 in a face (OBJ indices start at 1)");
        if (index < 0) {  // relative: -1 is the last vertex read so far
          const std::int64_t resolved = soup.vertex_count() + index;
          if (resolved < 0)
            ctx.fail_line(number, "relative vertex index " + std::to_string(index) + " reaches before the first vertex (" +
                                      std::to_string(soup.vertex_count()) + " read so far)");
          index = resolved + 1;
        }
        raw.push_back(index - 1);
      }
      if (raw.size() - start < 3)
        ctx.fail_line(number, "face with " + std::to_string(raw.size() - start) +
                                  " corners (at least 3 needed)");
      triangles += static_cast<std::int64_t>(raw.size() - start) - 2;
      if (triangles > ctx.params.max_faces)
        ctx.fail("more than " + std::to_string(ctx.params.max_faces) + " triangles (limit max_faces)");
      raw_start.push_back(start);
      raw_line.push_back(number);
    }
  }
  // Positive indices may refer to vertices defined later in the file: check at the end.
  raw_start.push_back(raw.size());
  std::vector<int> corners;
  for (std::size_t f = 0; f + 1 < raw_start.size(); ++f) {
    corners.clear();
    for (std::size_t k = raw_start[f]; k < raw_start[f + 1]; ++k) {
      if (raw[k] >= soup.vertex_count())
        ctx.fail_line(raw_line[f], "vertex index " + std::to_string(raw[k] + 1) + " out of range [1, " +
                                       std::to_string(soup.vertex_count()) + "]");
      corners.push_back(static_cast<int>(raw[k]));
    }
    add_polygon(soup, ctx, raw_line[f], corners);
  }
  return finish(soup, ctx);
}

}  // namespace cosk::io_detail
