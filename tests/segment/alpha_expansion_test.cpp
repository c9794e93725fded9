#include <cosk/core/errors.h>
#include <cosk/segment/alpha_expansion.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace cosk;

namespace {

/// A random problem on `n` nodes: a ring plus a few chords, data costs in [0, 1), weights in
/// [0, w_max).
PottsProblem random_problem(int n, int labels, double w_max, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  PottsProblem p;
  p.data_cost.resize(n, labels);
  for (int i = 0; i < n; ++i)
    for (int l = 0; l < labels; ++l) p.data_cost(i, l) = unit(rng);
  std::vector<std::pair<int, int>> e;
  for (int i = 0; i < n; ++i) e.emplace_back(i, (i + 1) % n);
  for (int i = 0; i + 3 < n; i += 2) e.emplace_back(i, i + 3);
  p.edges.resize(static_cast<Eigen::Index>(e.size()), 2);
  p.edge_weight.resize(static_cast<Eigen::Index>(e.size()));
  for (size_t k = 0; k < e.size(); ++k) {
    p.edges(static_cast<Eigen::Index>(k), 0) = e[k].first;
    p.edges(static_cast<Eigen::Index>(k), 1) = e[k].second;
    p.edge_weight(static_cast<Eigen::Index>(k)) = w_max * unit(rng);
  }
  return p;
}

double brute_force_minimum(const PottsProblem& p) {
  const auto n = static_cast<int>(p.data_cost.rows()), c = static_cast<int>(p.data_cost.cols());
  Eigen::VectorXi label = Eigen::VectorXi::Zero(n);
  double best = std::numeric_limits<double>::infinity();
  while (true) {
    best = std::min(best, potts_energy(p, label));
    int i = 0;
    while (i < n && ++label(i) == c) label(i++) = 0;
    if (i == n) break;
  }
  return best;
}

}  // namespace

TEST(AlphaExpansion, MatchesBruteForceOnTinyProblems) {
  // Alpha-expansion guarantees a factor 2 (Potts); on tiny problems it almost always finds the
  // optimum. Require the bound always and the optimum on most instances.
  int optimal = 0, total = 0;
  for (int n : {3, 5, 8})
    for (unsigned seed = 0; seed < 20; ++seed) {
      const PottsProblem p = random_problem(n, 3, 0.6, seed + 100u * static_cast<unsigned>(n));
      const AlphaExpansionResult r = alpha_expansion(p);
      const double best = brute_force_minimum(p);
      EXPECT_NEAR(r.energy, potts_energy(p, r.label), 1e-12);
      EXPECT_GE(r.energy, best - 1e-12);
      EXPECT_LE(r.energy, 2.0 * best + 1e-12);
      optimal += std::abs(r.energy - best) < 1e-9 ? 1 : 0;
      ++total;
    }
  EXPECT_GE(optimal, total * 9 / 10) << optimal << " of " << total << " optimal";
}

TEST(AlphaExpansion, IsAStrongLocalMinimum) {
  // No single expansion move (checked by brute force over all expansions of each label) can
  // lower the energy of the result.
  const PottsProblem p = random_problem(8, 3, 0.8, 7);
  const AlphaExpansionResult r = alpha_expansion(p);
  for (int alpha = 0; alpha < 3; ++alpha)
    for (int mask = 0; mask < (1 << 8); ++mask) {
      Eigen::VectorXi moved = r.label;
      for (int i = 0; i < 8; ++i)
        if (mask & (1 << i)) moved(i) = alpha;
      EXPECT_GE(potts_energy(p, moved), r.energy - 1e-12);
    }
}

TEST(AlphaExpansion, RespectsDataCostsWithoutSmoothness) {
  PottsProblem p = random_problem(40, 4, 0.0, 3);
  const AlphaExpansionResult r = alpha_expansion(p);
  for (int i = 0; i < 40; ++i) {
    Eigen::Index best = 0;
    p.data_cost.row(i).minCoeff(&best);
    EXPECT_EQ(r.label(i), best);
  }
}

TEST(AlphaExpansion, StrongSmoothnessGivesOneLabel) {
  PottsProblem p = random_problem(30, 3, 0.0, 5);
  p.edge_weight.setConstant(100.0);
  const AlphaExpansionResult r = alpha_expansion(p);
  for (int i = 1; i < 30; ++i) EXPECT_EQ(r.label(i), r.label(0));
  // ... the label with the least total data cost.
  Eigen::Index best = 0;
  p.data_cost.colwise().sum().minCoeff(&best);
  EXPECT_EQ(r.label(0), best);
}

TEST(AlphaExpansion, StartsFromAndImprovesAGivenLabelling) {
  const PottsProblem p = random_problem(8, 3, 0.5, 11);
  const Eigen::VectorXi start = Eigen::VectorXi::Constant(8, 2);
  const AlphaExpansionResult r = alpha_expansion(p, {.initial_label = start});
  EXPECT_LE(r.energy, potts_energy(p, start));
  EXPECT_GE(r.cycles, 1);
}

TEST(AlphaExpansion, IsDeterministic) {
  const PottsProblem p = random_problem(200, 5, 0.4, 13);
  const AlphaExpansionResult a = alpha_expansion(p), b = alpha_expansion(p);
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.energy, b.energy);
}

TEST(AlphaExpansion, RejectsBadInput) {
  PottsProblem p = random_problem(5, 2, 0.5, 1);
  PottsProblem bad = p;
  bad.edge_weight(0) = -1.0;
  EXPECT_THROW(alpha_expansion(bad), InvalidInput);
  bad = p;
  bad.edges(0, 1) = 9;
  EXPECT_THROW(alpha_expansion(bad), InvalidInput);
  bad = p;
  bad.data_cost(0, 0) = std::nan("");
  EXPECT_THROW(alpha_expansion(bad), InvalidInput);
  bad = p;
  bad.edge_weight.resize(1);
  EXPECT_THROW(alpha_expansion(bad), InvalidInput);
  EXPECT_THROW(alpha_expansion(p, {.initial_label = Eigen::VectorXi::Constant(5, 2)}),
               InvalidInput);
  EXPECT_THROW(alpha_expansion(p, {.max_cycles = 0}), InvalidInput);
}
