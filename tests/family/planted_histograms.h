#pragma once
// Synthetic families of edge histograms with planted parts, built in code (shared by the family
// tests and bench/family_bench.cpp). Every edge of part p has, for each informative descriptor
// k, a histogram of a Gaussian bump centred near mu(p, k); a noise descriptor's centre is drawn
// independently of the part.

#include <cosk/core/types.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace cosk::test {

struct PlantedFamily {
  std::vector<EdgeHistograms> shapes;
  std::vector<std::vector<int>> truth;  // per shape, per edge: planted part (-1 for empty edges)
};

class TestRng {
 public:
  explicit TestRng(std::uint64_t seed) : state_(seed) {}
  double uniform() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
  double normal() {  // Box-Muller
    const double u = uniform(), v = uniform();
    return std::sqrt(-2.0 * std::log(1.0 - u)) * std::cos(6.283185307179586 * v);
  }

 private:
  std::uint64_t state_;
};

struct PlantedParams {
  int shapes = 10;
  int edges_per_shape = 40;
  int parts = 4;
  int bins = 50;
  double jitter = 0.02;        // std-dev of an edge's bump centre around its part's, in [0,1] units
  double width = 0.05;         // std-dev of the bump
  int noise_descriptor = -1;   // descriptor whose centre ignores the part (-1: none)
  double empty_fraction = 0.0; // fraction of edges flagged empty
  std::uint64_t seed = 7;
};

inline PlantedFamily make_planted_family(const PlantedParams& p) {
  TestRng rng(p.seed);
  // part centres: well separated on at least the first informative descriptors
  std::vector<std::vector<double>> centre(static_cast<size_t>(p.parts),
                                          std::vector<double>(descriptor_count));
  for (int k = 0; k < descriptor_count; ++k)
    for (int part = 0; part < p.parts; ++part)
      centre[static_cast<size_t>(part)][static_cast<size_t>(k)] =
          0.15 + 0.7 * std::fmod((part + 0.5) / p.parts + 0.37 * k, 1.0);
  PlantedFamily fam;
  for (int s = 0; s < p.shapes; ++s) {
    EdgeHistograms h;
    h.bins = p.bins;
    h.H = Eigen::MatrixXd::Zero(p.edges_per_shape, descriptor_count * p.bins);
    h.empty.assign(static_cast<size_t>(p.edges_per_shape), false);
    std::vector<int> truth(static_cast<size_t>(p.edges_per_shape));
    for (int e = 0; e < p.edges_per_shape; ++e) {
      const int part = (e * p.parts) / p.edges_per_shape;
      truth[static_cast<size_t>(e)] = part;
      if (rng.uniform() < p.empty_fraction) {
        h.empty[static_cast<size_t>(e)] = true;
        truth[static_cast<size_t>(e)] = -1;
        continue;
      }
      for (int k = 0; k < descriptor_count; ++k) {
        const double mu = k == p.noise_descriptor
                              ? 0.1 + 0.8 * rng.uniform()
                              : centre[static_cast<size_t>(part)][static_cast<size_t>(k)] +
                                    p.jitter * rng.normal();
        double sum = 0.0;
        for (int b = 0; b < p.bins; ++b) {
          const double x = (b + 0.5) / p.bins;
          const double v = std::exp(-0.5 * (x - mu) * (x - mu) / (p.width * p.width)) + 1e-6;
          h.H(e, k * p.bins + b) = v;
          sum += v;
        }
        h.H.block(e, k * p.bins, 1, p.bins) /= sum;
      }
    }
    fam.shapes.push_back(std::move(h));
    fam.truth.push_back(std::move(truth));
  }
  return fam;
}

// Stacks the non-empty rows of a family (family order), with their planted part.
inline Eigen::MatrixXd stacked_rows(const PlantedFamily& fam, std::vector<int>* truth = nullptr) {
  Eigen::Index used = 0;
  for (const auto& h : fam.shapes)
    for (bool e : h.empty) used += e ? 0 : 1;
  Eigen::MatrixXd rows(used, fam.shapes.front().H.cols());
  Eigen::Index r = 0;
  for (size_t s = 0; s < fam.shapes.size(); ++s)
    for (Eigen::Index e = 0; e < fam.shapes[s].H.rows(); ++e)
      if (!fam.shapes[s].empty[static_cast<size_t>(e)]) {
        rows.row(r++) = fam.shapes[s].H.row(e);
        if (truth != nullptr) truth->push_back(fam.truth[s][static_cast<size_t>(e)]);
      }
  return rows;
}

// Purity: fraction of items whose predicted cluster's majority truth equals their truth.
inline double purity(const std::vector<int>& predicted, const std::vector<int>& truth, int k,
                     int parts) {
  std::vector<std::vector<int>> count(static_cast<size_t>(k), std::vector<int>(parts, 0));
  int n = 0;
  for (size_t i = 0; i < predicted.size(); ++i) {
    if (truth[i] < 0 || predicted[i] < 0) continue;
    ++count[static_cast<size_t>(predicted[i])][static_cast<size_t>(truth[i])];
    ++n;
  }
  int hit = 0;
  for (const auto& row : count) {
    int best = 0;
    for (int v : row) best = std::max(best, v);
    hit += best;
  }
  return n > 0 ? static_cast<double>(hit) / n : 0.0;
}

}  // namespace cosk::test
