#pragma once
// A minimal OFF reader for tests and benchmarks of stages that precede the io stage's reader
// (triangles only; polygons are fanned). Throws std::runtime_error on malformed files.

#include <cosk/core/types.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cosk::test {

inline Mesh read_off(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  const auto next_token = [&](std::string& token) {
    while (in >> token) {
      if (token[0] != '#') return true;
      std::string rest;
      std::getline(in, rest);
    }
    return false;
  };
  std::string token;
  if (!next_token(token) || token != "OFF") throw std::runtime_error(path.string() + ": not OFF");
  long nv = 0, nf = 0, ne = 0;
  if (!(in >> nv >> nf >> ne) || nv <= 0 || nf <= 0)
    throw std::runtime_error(path.string() + ": bad OFF header");
  Mesh m;
  m.V.resize(nv, 3);
  for (long v = 0; v < nv; ++v)
    if (!(in >> m.V(v, 0) >> m.V(v, 1) >> m.V(v, 2)))
      throw std::runtime_error(path.string() + ": truncated vertices");
  std::vector<std::array<int, 3>> tris;
  for (long f = 0; f < nf; ++f) {
    int k = 0;
    if (!(in >> k) || k < 3) throw std::runtime_error(path.string() + ": bad face");
    std::vector<int> idx(static_cast<size_t>(k));
    for (int& i : idx)
      if (!(in >> i)) throw std::runtime_error(path.string() + ": truncated faces");
    for (int t = 1; t + 1 < k; ++t) tris.push_back({idx[0], idx[t], idx[t + 1]});
  }
  m.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t f = 0; f < tris.size(); ++f)
    for (int c = 0; c < 3; ++c) m.F(static_cast<Eigen::Index>(f), c) = tris[f][c];
  return m;
}

}  // namespace cosk::test
