// PLY reader: ascii, binary_little_endian and binary_big_endian. The 'vertex' element must have
// scalar x, y, z; the 'face' element a list 'vertex_indices' (or 'vertex_index') of an integer
// type. Every other element and property is read and skipped. Element counts are checked against
// the body size before anything is allocated.

#include "io/detail/mesh_reader.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

namespace cosk::io_detail {

namespace {

enum class Type { i8, u8, i16, u16, i32, u32, f32, f64 };

std::optional<Type> parse_type(std::string_view s) {
  if (s == "char" || s == "int8") return Type::i8;
  if (s == "uchar" || s == "uint8") return Type::u8;
  if (s == "short" || s == "int16") return Type::i16;
  if (s == "ushort" || s == "uint16") return Type::u16;
  if (s == "int" || s == "int32") return Type::i32;
  if (s == "uint" || s == "uint32") return Type::u32;
  if (s == "float" || s == "float32") return Type::f32;
  if (s == "double" || s == "float64") return Type::f64;
  return std::nullopt;
}

std::size_t size_of(Type t) {
  switch (t) {
    case Type::i8: case Type::u8: return 1;
    case Type::i16: case Type::u16: return 2;
    case Type::i32: case Type::u32: case Type::f32: return 4;
    case Type::f64: return 8;
  }
  return 1;
}

bool is_integer(Type t) { return t != Type::f32 && t != Type::f64; }

struct Property {
  std::string name;
  bool list = false;
  Type count_type = Type::u8;  // lists only
  Type type = Type::f32;       // scalar type or list item type
};

struct Element {
  std::string name;
  std::int64_t count = 0;
  std::int64_t header_line = 0;
  std::vector<Property> properties;
};

enum class Format { ascii, little, big };

/// Reads values from the body, in binary or as ascii tokens.
class Body {
 public:
  Body(std::string_view bytes, Format format, const Context& ctx)
      : bytes_(bytes), format_(format), ctx_(ctx), tokens_(bytes) {}

  /// The next value of type t, as a double; `what` names it in errors.
  double read(Type t, const Element& e, std::int64_t record) {
    if (format_ == Format::ascii) {
      std::string_view token;
      if (!tokens_.next(token)) truncated(e, record);
      double v = 0.0;
      if (!parse_double(token, v))
        ctx_.fail("bad number " + quote(token) + " in element '" + e.name + "' record " +
                  std::to_string(record));
      return v;
    }
    const std::size_t n = size_of(t);
    if (bytes_.size() - pos_ < n) truncated(e, record);
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + pos_, n);
    pos_ += n;
    const bool swap = (format_ == Format::big) != (std::endian::native == std::endian::big);
    if (swap)
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (t) {
      case Type::i8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
      case Type::u8: { std::uint8_t v; std::memcpy(&v, b, 1); return v; }
      case Type::i16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::u16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::i32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::u32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::f32: { float v; std::memcpy(&v, b, 4); return v; }
      case Type::f64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0.0;
  }

  /// Whether `count` items of type t can still be there (binary: enough bytes; ascii: enough
  /// characters for one-digit tokens).
  bool can_hold(std::int64_t count, Type t) const {
    const std::size_t left = format_ == Format::ascii ? bytes_.size() : bytes_.size() - pos_;
    const std::size_t per = format_ == Format::ascii ? 1 : size_of(t);
    return count >= 0 && static_cast<std::uint64_t>(count) <= left / per;
  }

  /// Describes what is left after the last element, or empty when only whitespace is.
  std::string leftover() {
    if (format_ == Format::ascii) {
      std::string_view token;
      return tokens_.next(token) ? "extra data " + quote(token) : "";
    }
    for (std::size_t i = pos_; i < bytes_.size(); ++i)
      if (!is_space(bytes_[i])) return std::to_string(bytes_.size() - pos_) + " extra bytes";
    return "";
  }

 private:
  [[noreturn]] void truncated(const Element& e, std::int64_t record) const {
    ctx_.fail("truncated: the file ends inside element '" + e.name + "' record " +
              std::to_string(record) + " of " + std::to_string(e.count));
  }

  std::string_view bytes_;
  std::size_t pos_ = 0;
  Format format_;
  const Context& ctx_;
  Tokens tokens_;
};

/// An integral value in [lo, hi] or a failure naming it.
std::int64_t as_index(double v, const Context& ctx, const std::string& what) {
  if (!std::isfinite(v) || v != std::floor(v)) ctx.fail(what + " is not an integer");
  if (v < 0) ctx.fail(what + " is negative (" + std::to_string(static_cast<std::int64_t>(v)) + ")");
  if (v > static_cast<double>(std::numeric_limits<int>::max())) ctx.fail(what + " is too large");
  return static_cast<std::int64_t>(v);
}

}  // namespace

Mesh read_ply(std::string_view bytes, const Context& ctx) {
  const std::string_view text = skip_bom(bytes);
  Lines lines(text);
  std::string_view line;
  if (!lines.next(line) || strip_comment(line) != "ply")
    ctx.fail("not a PLY file: the first line is not 'ply'");

  std::optional<Format> format;
  std::vector<Element> elements;
  bool ended = false;
  while (lines.next(line)) {
    const std::int64_t number = lines.number();
    require_text(line, ctx, "PLY header");
    Tokens t(line);
    std::string_view key, a, b, c, d;
    if (!t.next(key)) continue;
    if (key == "end_header") { ended = true; break; }
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      if (!t.next(a) || !t.next(b)) ctx.fail_line(number, "bad PLY format line");
      if (a == "ascii") format = Format::ascii;
      else if (a == "binary_little_endian") format = Format::little;
      else if (a == "binary_big_endian") format = Format::big;
      else ctx.fail_line(number, "unknown PLY format " + quote(a));
    } else if (key == "element") {
      std::int64_t count = 0;
      if (!t.next(a) || !t.next(b) || !parse_int64(b, count) || !t.empty_rest())
        ctx.fail_line(number, "bad PLY element line (expected 'element NAME COUNT')");
      if (count < 0) ctx.fail_line(number, "negative element count " + std::to_string(count));
      elements.push_back({std::string(a), count, number, {}});
    } else if (key == "property") {
      if (elements.empty()) ctx.fail_line(number, "PLY property before any element");
      Property p;
      if (!t.next(a)) ctx.fail_line(number, "bad PLY property line");
      if (a == "list") {
        if (!t.next(b) || !t.next(c) || !t.next(d) || !t.empty_rest())
          ctx.fail_line(number, "bad PLY list property (expected 'property list COUNT ITEM NAME')");
        const auto ct = parse_type(b), it = parse_type(c);
        if (!ct || !it) ctx.fail_line(number, "unknown PLY type in " + quote(line));
        if (!is_integer(*ct)) ctx.fail_line(number, "PLY list count type must be an integer type");
        p = {std::string(d), true, *ct, *it};
      } else {
        if (!t.next(b) || !t.empty_rest()) ctx.fail_line(number, "bad PLY property line");
        const auto ty = parse_type(a);
        if (!ty) ctx.fail_line(number, "unknown PLY type " + quote(a));
        p = {std::string(b), false, Type::u8, *ty};
      }
      elements.back().properties.push_back(p);
    } else {
      ctx.fail_line(number, "unknown PLY header line starting with " + quote(key));
    }
  }
  if (!ended) ctx.fail("truncated: the PLY header has no 'end_header'");
  if (!format) ctx.fail("the PLY header has no 'format' line");
  const std::string_view body = text.substr(text.size() - lines.remaining());
  if (*format == Format::ascii) require_text(body, ctx, "PLY");

  // Locate the vertex positions and the face corner list; check counts before allocating.
  const Element* vertex = nullptr;
  const Element* face = nullptr;
  int px = -1, py = -1, pz = -1, pf = -1;
  std::int64_t least = 0;  // bytes (binary) or characters (ascii) the body needs at least
  for (const Element& e : elements) {
    if (e.count > 0 && e.properties.empty())
      ctx.fail_line(e.header_line, "PLY element '" + e.name + "' has no properties");
    std::int64_t per = 0;
    for (std::size_t i = 0; i < e.properties.size(); ++i) {
      const Property& p = e.properties[i];
      per += *format == Format::ascii ? 2 : static_cast<std::int64_t>(size_of(p.list ? p.count_type : p.type));
      if (&e == vertex || (!vertex && e.name == "vertex")) {
        if (!p.list && p.name == "x") px = static_cast<int>(i);
        if (!p.list && p.name == "y") py = static_cast<int>(i);
        if (!p.list && p.name == "z") pz = static_cast<int>(i);
      }
      if ((!face && e.name == "face") || &e == face)
        if (p.list && (p.name == "vertex_indices" || p.name == "vertex_index") && pf < 0) {
          if (!is_integer(p.type)) ctx.fail("PLY face list '" + p.name + "' must have an integer type");
          pf = static_cast<int>(i);
        }
    }
    if (e.name == "vertex" && !vertex) vertex = &e;
    if (e.name == "face" && !face) face = &e;
    // The last ascii token needs no separator: one character of slack.
    const auto left = static_cast<std::int64_t>(body.size()) + (*format == Format::ascii) - least;
    if (e.count > 0 && (e.count > left || per > left / e.count))
      ctx.fail("truncated or absurd count: element '" + e.name + "' declares " + std::to_string(e.count) +
               " records, which need at least " +
               (e.count > left ? std::to_string(e.count) : std::to_string(e.count * per)) +
               " bytes, but only " + std::to_string(std::max<std::int64_t>(left, 0)) + " are left");
    least += e.count * per;
  }
  if (!vertex) ctx.fail("no vertices (the PLY header has no 'vertex' element)");
  if (px < 0 || py < 0 || pz < 0) ctx.fail("the PLY 'vertex' element lacks x, y or z");
  if (!face || face->count == 0) ctx.fail("no faces (the PLY header has no 'face' records)");
  if (pf < 0) ctx.fail("the PLY 'face' element has no 'vertex_indices' list");
  if (vertex->count > ctx.params.max_vertices)
    ctx.fail("header declares " + std::to_string(vertex->count) + " vertices, more than the limit of " +
             std::to_string(ctx.params.max_vertices));
  if (face->count > ctx.params.max_faces)
    ctx.fail("header declares " + std::to_string(face->count) + " faces, more than the limit of " +
             std::to_string(ctx.params.max_faces));

  Soup soup;
  soup.xyz.reserve(static_cast<std::size_t>(3 * vertex->count));
  soup.tri.reserve(static_cast<std::size_t>(3 * face->count));
  Body in(body, *format, ctx);
  std::vector<int> corners;
  for (const Element& e : elements) {
    const bool is_vertex = &e == vertex, is_face = &e == face;
    for (std::int64_t r = 0; r < e.count; ++r) {
      double xyz[3] = {0, 0, 0};
      for (std::size_t i = 0; i < e.properties.size(); ++i) {
        const Property& p = e.properties[i];
        if (!p.list) {
          const double v = in.read(p.type, e, r);
          if (is_vertex) {
            if (static_cast<int>(i) == px) xyz[0] = v;
            if (static_cast<int>(i) == py) xyz[1] = v;
            if (static_cast<int>(i) == pz) xyz[2] = v;
          }
          continue;
        }
        const double n = in.read(p.count_type, e, r);
        const std::string where = "element '" + e.name + "' record " + std::to_string(r);
        const std::int64_t k = as_index(n, ctx, "list length in " + where);
        if (!in.can_hold(k, p.type))
          ctx.fail("truncated: the list in " + where + " declares " + std::to_string(k) +
                   " items, more than the file holds");
        const bool corners_list = is_face && static_cast<int>(i) == pf;
        if (corners_list) corners.clear();
        for (std::int64_t j = 0; j < k; ++j) {
          const double v = in.read(p.type, e, r);
          if (!corners_list) continue;
          const std::int64_t index = as_index(v, ctx, "vertex index in face " + std::to_string(r));
          if (index >= vertex->count)
            ctx.fail("vertex index " + std::to_string(index) + " out of range [0, " +
                     std::to_string(vertex->count) + ") in face " + std::to_string(r));
          corners.push_back(static_cast<int>(index));
        }
        if (corners_list && k < 3)
          ctx.fail("face " + std::to_string(r) + " has " + std::to_string(k) + " corners (at least 3 needed)");
        if (corners_list) add_polygon(soup, ctx, 0, corners);
      }
      if (is_vertex) add_vertex(soup, ctx, 0, xyz[0], xyz[1], xyz[2]);
    }
  }
  const std::string extra = in.leftover();
  if (!extra.empty())
    ctx.fail("counts do not match: " + extra + " after the last PLY element");
  return finish(soup, ctx);
}

}  // namespace cosk::io_detail
