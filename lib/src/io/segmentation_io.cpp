#include <cosk/io/segmentation_io.h>

#include "io/detail/text_output.h"

#include <cosk/core/errors.h>

#include <charconv>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace cosk {

namespace {

std::string read_all(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InvalidInput(with_context(path.string(), "no such file"));
  if (std::filesystem::is_directory(path, ec))
    throw InvalidInput(with_context(path.string(), "is a folder, not a .seg file"));
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InvalidInput(with_context(path.string(), "cannot be opened for reading"));
  std::string bytes{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  if (file.bad()) throw InvalidInput(with_context(path.string(), "read error"));
  return bytes;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

}  // namespace

Eigen::VectorXi read_segmentation(const std::filesystem::path& path,
                                  const ReadSegmentationParams& params) {
  const std::string name = path.string();
  std::string bytes = read_all(path);
  std::string_view text(bytes);
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);

  std::vector<int> labels;
  long long line_number = 0;
  long long first_blank = 0;  // line of the first blank line seen, 0: none (yet)
  size_t pos = 0;
  while (pos < text.size()) {
    ++line_number;
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    while (!line.empty() && is_blank(line.front())) line.remove_prefix(1);
    while (!line.empty() && is_blank(line.back())) line.remove_suffix(1);
    if (line.empty()) {
      if (first_blank == 0) first_blank = line_number;
      continue;
    }
    if (first_blank != 0)
      throw InvalidInput(with_context(name, "line " + std::to_string(first_blank) +
                                                ": blank line where a label was expected"));
    long long value = 0;
    const auto [ptr, ec] = std::from_chars(line.data(), line.data() + line.size(), value);
    const std::string shown(line.substr(0, 32));
    if (ec == std::errc::result_out_of_range)
      throw InvalidInput(with_context(name, "line " + std::to_string(line_number) +
                                                ": label out of range: '" + shown + "'"));
    if (ec != std::errc{} || ptr != line.data() + line.size())
      throw InvalidInput(with_context(name, "line " + std::to_string(line_number) +
                                                ": expected one integer label, got '" + shown +
                                                "'"));
    if (value < 0)
      throw InvalidInput(with_context(name, "line " + std::to_string(line_number) +
                                                ": negative label " + std::to_string(value)));
    if (value > params.max_label)
      throw InvalidInput(with_context(name, "line " + std::to_string(line_number) + ": label " +
                                                std::to_string(value) + " exceeds " +
                                                std::to_string(params.max_label)));
    labels.push_back(static_cast<int>(value));
  }
  if (labels.empty()) throw InvalidInput(with_context(name, "empty segmentation, no labels"));
  if (params.expected_faces >= 0 &&
      static_cast<long long>(labels.size()) != params.expected_faces)
    throw InvalidInput(with_context(name, std::to_string(labels.size()) + " labels for " +
                                              std::to_string(params.expected_faces) + " faces"));
  return Eigen::Map<const Eigen::VectorXi>(labels.data(), static_cast<Eigen::Index>(labels.size()));
}

void write_segmentation(const std::filesystem::path& path, const Eigen::VectorXi& labels) {
  if (labels.size() == 0)
    throw InvalidInput(with_context(path.string(), "cannot write an empty segmentation"));
  if (labels.minCoeff() < 0)
    throw InvalidInput(with_context(path.string(), "cannot write a negative label " +
                                                       std::to_string(labels.minCoeff())));
  std::string out;
  out.reserve(static_cast<size_t>(labels.size()) * 3);
  for (Eigen::Index f = 0; f < labels.size(); ++f) {
    detail::append_number(out, labels(f));
    out += '\n';
  }
  detail::write_file(path, out);
}

}  // namespace cosk
