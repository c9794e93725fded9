#include <cosk/io/read_mesh.h>

#include "io/detail/mesh_reader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

namespace cosk {

namespace fs = std::filesystem;

namespace {

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// Cheap content sniffing, used only to hint at a wrong extension in an error message.
const char* looks_like(std::string_view bytes) {
  if (bytes.size() >= 3 && static_cast<unsigned char>(bytes[0]) == 0xef) bytes.remove_prefix(3);
  auto starts = [&](std::string_view prefix) { return bytes.substr(0, prefix.size()) == prefix; };
  if (starts("ply\n") || starts("ply\r")) return "ply";
  if (starts("OFF") || starts("COFF") || starts("NOFF")) return "off";
  if (starts("solid ") && bytes.find("facet") != std::string_view::npos) return "stl";
  if (starts("v ") || starts("mtllib") || starts("o ")) return "obj";
  if (bytes.size() >= 84 && bytes.size() % 50 == 34) return "stl";
  return nullptr;
}

}  // namespace

Mesh read_mesh(const fs::path& path, const ReadMeshParams& params) {
  io_detail::Context ctx{path.filename().string(), params};
  if (ctx.name.empty()) ctx.name = path.string().empty() ? "<empty path>" : path.string();

  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
      ctx.fail("cannot access file (" + ec.message() + ")");
    ctx.fail("no such file");
  }
  if (fs::is_directory(status)) ctx.fail("is a folder, not a mesh file");
  if (!fs::is_regular_file(status)) ctx.fail("not a regular file");

  const std::string ext = lower_extension(path);
  using Reader = Mesh (*)(std::string_view, const io_detail::Context&);
  Reader reader = nullptr;
  if (ext == ".off") reader = io_detail::read_off;
  else if (ext == ".obj") reader = io_detail::read_obj;
  else if (ext == ".ply") reader = io_detail::read_ply;
  else if (ext == ".stl") reader = io_detail::read_stl;
  else
    ctx.fail("unknown extension " + (ext.empty() ? std::string("(none)") : "'" + ext + "'") +
             " (expected .off, .obj, .ply or .stl)");

  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) ctx.fail("cannot determine file size (" + ec.message() + ")");
  if (size == 0) ctx.fail("empty file");
  if (size > static_cast<std::uintmax_t>(params.max_file_bytes))
    ctx.fail("file of " + std::to_string(size) + " bytes exceeds the limit of " +
             std::to_string(params.max_file_bytes) + " bytes (max_file_bytes)");

  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw IoError(with_context(ctx.name, std::string("cannot open file (") +
                                             (err ? std::strerror(err) : "unknown error") + ")"));
  }
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size))
    throw IoError(with_context(ctx.name, "read " + std::to_string(in.gcount()) + " of " +
                                             std::to_string(size) + " bytes"));
  try {
    return reader(bytes, ctx);
  } catch (const InvalidInput& e) {
    const char* other = looks_like(bytes);
    if (other == nullptr || ext == std::string(".") + other) throw;
    throw InvalidInput(std::string(e.what()) + " (the content looks like a ." + other + " file)");
  }
}

}  // namespace cosk
