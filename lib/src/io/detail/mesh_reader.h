#pragma once
// Private plumbing shared by the mesh readers: the error context, text lines and tokens, strict
// number parsing, building the Mesh from flat arrays. Never installed.

#include <cosk/core/errors.h>
#include <cosk/core/types.h>
#include <cosk/io/read_mesh.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cosk::io_detail {

/// Who is being read and within which limits; every error goes through `fail`.
struct Context {
  std::string name;       // file name used as the prefix of every message
  ReadMeshParams params;

  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void fail_line(std::int64_t line, const std::string& what) const;
};

/// Flat vertex and triangle arrays filled by a reader; `finish` turns them into a Mesh.
struct Soup {
  std::vector<double> xyz;  // 3 per vertex
  std::vector<int> tri;     // 3 per triangle, zero-based

  std::int64_t vertex_count() const { return static_cast<std::int64_t>(xyz.size() / 3); }
  std::int64_t face_count() const { return static_cast<std::int64_t>(tri.size() / 3); }
};

/// Appends a vertex after checking the coordinates are finite and the vertex limit.
void add_vertex(Soup& soup, const Context& ctx, std::int64_t line, double x, double y, double z);

/// Appends the fan triangulation of a polygon of zero-based, already range-checked indices.
void add_polygon(Soup& soup, const Context& ctx, std::int64_t line, const std::vector<int>& corners);

/// Checks there are vertices and faces and copies the soup into a Mesh.
Mesh finish(const Soup& soup, const Context& ctx);

/// Throws when the text contains bytes that no text mesh file holds (controls other than
/// tab/LF/CR/FF/VT, DEL); bytes >= 0x80 (UTF-8) are allowed.
void require_text(std::string_view text, const Context& ctx, const char* format);

/// Iterates over the lines of a text, numbering them from 1; handles LF, CRLF and CR.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  /// Next line without its terminator; false at the end.
  bool next(std::string_view& line);
  std::int64_t number() const { return number_; }
  /// Bytes not consumed yet.
  std::size_t remaining() const { return text_.size() - pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::int64_t number_ = 0;
};

/// Removes a `#` comment and surrounding whitespace.
std::string_view strip_comment(std::string_view line);

/// Whitespace-separated tokens of a line (space, tab, CR, FF, VT).
class Tokens {
 public:
  explicit Tokens(std::string_view s) : s_(s) {}
  bool next(std::string_view& token);
  bool empty_rest();  // true when only whitespace is left

 private:
  std::string_view s_;
  std::size_t pos_ = 0;
};

bool is_space(char c);

/// Strict parses of a whole token; false when the token is not exactly one number.
bool parse_double(std::string_view token, double& value);
bool parse_int64(std::string_view token, std::int64_t& value);

/// Strips a UTF-8 byte-order mark.
std::string_view skip_bom(std::string_view text);

/// "'tok'" quoted and shortened to at most 32 characters with unprintable bytes escaped.
std::string quote(std::string_view token);

Mesh read_off(std::string_view bytes, const Context& ctx);
Mesh read_obj(std::string_view bytes, const Context& ctx);
Mesh read_ply(std::string_view bytes, const Context& ctx);
Mesh read_stl(std::string_view bytes, const Context& ctx);

}  // namespace cosk::io_detail
