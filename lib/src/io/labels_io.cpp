#include <cosk/io/labels_io.h>

#include <cosk/core/errors.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <utility>

namespace cosk {
namespace {

constexpr long long max_unbounded_faces = 100'000'000;  // largest id accepted without face_count

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

}  // namespace

FaceLabels read_face_labels(const std::filesystem::path& file, const ReadFaceLabelsParams& params) {
  const std::string ctx = file.filename().string();
  std::ifstream in(file);
  if (!in) throw IoError(with_context(file.string(), "cannot open label file"));

  // (label index, 1-based face id, line number) in file order.
  std::vector<std::string> names;
  std::vector<std::pair<int, long long>> listed;
  std::vector<int> listed_line;
  std::string line;
  int line_no = 0;
  int pending = -1, pending_line = 0;  // label whose id line comes next
  while (std::getline(in, line)) {
    ++line_no;
    const std::string text = trim(line);
    if (text.empty()) continue;
    if (pending < 0) {
      const auto it = std::find(names.begin(), names.end(), text);
      pending = static_cast<int>(it - names.begin());
      if (it == names.end()) names.push_back(text);
      pending_line = line_no;
      continue;
    }
    const char* p = text.data();
    const char* end = text.data() + text.size();
    while (p < end) {
      while (p < end && (*p == ' ' || *p == '\t')) ++p;
      if (p == end) break;
      long long id = 0;
      const auto [next, ec] = std::from_chars(p, end, id);
      if (ec != std::errc() || (next < end && *next != ' ' && *next != '\t'))
        throw InvalidInput(with_context(ctx, "line " + std::to_string(line_no) +
                                                 ": not a face id: '" +
                                                 std::string(p, std::min<size_t>(
                                                                    20, static_cast<size_t>(end - p))) +
                                                 "'"));
      listed.emplace_back(pending, id);
      listed_line.push_back(line_no);
      p = next;
    }
    pending = -1;
  }
  if (pending >= 0)
    throw InvalidInput(with_context(ctx, "line " + std::to_string(pending_line) + ": label '" +
                                             names[static_cast<size_t>(pending)] +
                                             "' has no line of face ids"));
  if (names.empty()) throw InvalidInput(with_context(ctx, "no labels"));

  long long count = params.face_count;
  if (count < 0) {
    count = 0;
    for (const auto& [label, id] : listed) count = std::max(count, id);
    if (count > max_unbounded_faces)
      throw InvalidInput(with_context(ctx, "face id " + std::to_string(count) +
                                               " is implausibly large (give the face count)"));
  }
  FaceLabels result;
  result.names = std::move(names);
  result.face_label = Eigen::VectorXi::Constant(static_cast<Eigen::Index>(count), -1);
  for (size_t k = 0; k < listed.size(); ++k) {
    const auto [label, id] = listed[k];
    if (id < 1 || id > count)
      throw InvalidInput(with_context(ctx, "line " + std::to_string(listed_line[k]) +
                                               ": face id " + std::to_string(id) +
                                               " outside [1, " + std::to_string(count) + "]"));
    int& slot = result.face_label(static_cast<Eigen::Index>(id - 1));
    if (slot >= 0)
      throw InvalidInput(with_context(ctx, "line " + std::to_string(listed_line[k]) + ": face " +
                                               std::to_string(id) + " listed twice"));
    slot = label;
  }
  result.unlabelled = static_cast<int>((result.face_label.array() < 0).count());
  if (params.require_every_face && result.unlabelled > 0)
    throw InvalidInput(with_context(ctx, std::to_string(result.unlabelled) + " of " +
                                             std::to_string(count) + " faces have no label"));
  return result;
}

}  // namespace cosk
