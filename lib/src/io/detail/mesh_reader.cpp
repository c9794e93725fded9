#include "io/detail/mesh_reader.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <system_error>

namespace cosk::io_detail {

void Context::fail(const std::string& what) const { throw InvalidInput(with_context(name, what)); }

void Context::fail_line(std::int64_t line, const std::string& what) const {
  if (line <= 0) fail(what);
  fail("line " + std::to_string(line) + ": " + what);
}

void add_vertex(Soup& soup, const Context& ctx, std::int64_t line, double x, double y, double z) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    ctx.fail_line(line, "vertex " + std::to_string(soup.vertex_count()) +
                            " has a NaN or infinite coordinate");
  if (soup.vertex_count() >= ctx.params.max_vertices)
    ctx.fail("more than " + std::to_string(ctx.params.max_vertices) +
             " vertices (limit max_vertices)");
  soup.xyz.insert(soup.xyz.end(), {x, y, z});
}

void add_polygon(Soup& soup, const Context& ctx, std::int64_t line,
                 const std::vector<int>& corners) {
  if (corners.size() < 3)
    ctx.fail_line(line, "face " + std::to_string(soup.face_count()) + " has " +
                            std::to_string(corners.size()) + " corners (at least 3 needed)");
  const auto triangles = static_cast<std::int64_t>(corners.size()) - 2;
  if (soup.face_count() + triangles > ctx.params.max_faces)
    ctx.fail("more than " + std::to_string(ctx.params.max_faces) +
             " triangles (limit max_faces)");
  for (std::size_t k = 1; k + 1 < corners.size(); ++k)
    soup.tri.insert(soup.tri.end(), {corners[0], corners[k], corners[k + 1]});
}

Mesh finish(const Soup& soup, const Context& ctx) {
  if (soup.vertex_count() == 0) ctx.fail("no vertices");
  if (soup.face_count() == 0) ctx.fail("no faces");
  Mesh mesh;
  mesh.V.resize(soup.vertex_count(), 3);
  for (std::int64_t i = 0; i < soup.vertex_count() * 3; ++i) mesh.V.data()[i] = soup.xyz[static_cast<std::size_t>(i)];
  mesh.F.resize(soup.face_count(), 3);
  for (std::int64_t i = 0; i < soup.face_count() * 3; ++i) mesh.F.data()[i] = soup.tri[static_cast<std::size_t>(i)];
  return mesh;
}

void require_text(std::string_view text, const Context& ctx, const char* format) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    const bool control = (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v') ||
                         c == 0x7f;
    if (control) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      ctx.fail(std::string("unreadable bytes: binary byte ") + hex + " at offset " +
               std::to_string(i) + " in a text " + format + " file");
    }
  }
}

bool Lines::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  std::size_t end = pos_;
  while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r') ++end;
  line = text_.substr(pos_, end - pos_);
  if (end < text_.size()) {
    if (text_[end] == '\r' && end + 1 < text_.size() && text_[end + 1] == '\n') ++end;
    ++end;
  }
  pos_ = end;
  ++number_;
  return true;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

std::string_view strip_comment(std::string_view line) {
  const auto hash = line.find('#');
  if (hash != std::string_view::npos) line = line.substr(0, hash);
  while (!line.empty() && is_space(line.front())) line.remove_prefix(1);
  while (!line.empty() && is_space(line.back())) line.remove_suffix(1);
  return line;
}

bool Tokens::next(std::string_view& token) {
  while (pos_ < s_.size() && is_space(s_[pos_])) ++pos_;
  if (pos_ >= s_.size()) return false;
  const std::size_t start = pos_;
  while (pos_ < s_.size() && !is_space(s_[pos_])) ++pos_;
  token = s_.substr(start, pos_ - start);
  return true;
}

bool Tokens::empty_rest() {
  while (pos_ < s_.size() && is_space(s_[pos_])) ++pos_;
  return pos_ >= s_.size();
}

bool parse_double(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty() || token.front() == '+') return false;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  if (ptr != end) return false;
  if (ec == std::errc::result_out_of_range) {
    // Overflow is reported as a non-finite coordinate; underflow is a tiny number.
    const bool negative = token.front() == '-';
    bool overflow = false;
    for (char c : token)
      if (c == 'e' || c == 'E') {
        const auto exponent = token.substr(token.find_first_of("eE") + 1);
        overflow = exponent.empty() || exponent.front() != '-';
        break;
      }
    if (overflow)
      value = negative ? -std::numeric_limits<double>::infinity()
                       : std::numeric_limits<double>::infinity();
    else
      value = 0.0;
    return true;
  }
  return ec == std::errc();
}

bool parse_int64(std::string_view token, std::int64_t& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty() || token.front() == '+') return false;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  return ec == std::errc() && ptr == end;
}

std::string_view skip_bom(std::string_view text) {
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xef &&
      static_cast<unsigned char>(text[1]) == 0xbb && static_cast<unsigned char>(text[2]) == 0xbf)
    text.remove_prefix(3);
  return text;
}

std::string quote(std::string_view token) {
  std::string out = "'";
  const std::size_t n = std::min<std::size_t>(token.size(), 32);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  if (token.size() > n) out += "...";
  return out + "'";
}

}  // namespace cosk::io_detail
