#pragma once
// Deterministic text output shared by cosk's writers (never installed).

#include <cosk/core/errors.h>

#include <charconv>
#include <concepts>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace cosk::detail {

/// Appends `value` in its shortest round-trip form (integers exactly; doubles so that reading
/// them back gives the same bits). Locale independent.
template <class T>
  requires std::integral<T> || std::floating_point<T>
void append_number(std::string& out, T value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, ec == std::errc{} ? end : buffer);
}

/// Writes `bytes` to `path` (created or truncated), binary mode so bytes are the same on every
/// platform. \throws IoError naming the file when it cannot be opened or written.
inline void write_file(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) throw IoError(with_context(path.string(), "cannot open for writing"));
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.close();
  if (!file) throw IoError(with_context(path.string(), "write failed"));
}

}  // namespace cosk::detail
