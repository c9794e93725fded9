#include <cosk/segment/alpha_expansion.h>

#include <cosk/core/errors.h>

#include <maxflow/graph.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace cosk {
namespace {

using FlowGraph = maxflow::Graph<double, double, double>;

[[noreturn]] void maxflow_error(const char* message) {
  throw SolverError(std::string("alpha_expansion: max-flow failed: ") + message);
}

void check_problem(const PottsProblem& problem) {
  const Eigen::Index np = problem.data_cost.rows();
  if (problem.data_cost.cols() < 1 && np > 0)
    throw InvalidInput("alpha_expansion: data cost has no label columns");
  if (!problem.data_cost.allFinite())
    throw InvalidInput("alpha_expansion: non-finite data cost");
  if (problem.edge_weight.size() != problem.edges.rows())
    throw InvalidInput("alpha_expansion: " + std::to_string(problem.edges.rows()) +
                       " edges but " + std::to_string(problem.edge_weight.size()) + " weights");
  for (Eigen::Index e = 0; e < problem.edges.rows(); ++e) {
    const int p = problem.edges(e, 0), q = problem.edges(e, 1);
    if (p < 0 || q < 0 || p >= np || q >= np || p == q)
      throw InvalidInput("alpha_expansion: edge " + std::to_string(e) + " (" +
                         std::to_string(p) + ", " + std::to_string(q) + ") is invalid for " +
                         std::to_string(np) + " nodes");
    const double w = problem.edge_weight(e);
    if (!std::isfinite(w) || w < 0)
      throw InvalidInput("alpha_expansion: edge " + std::to_string(e) +
                         " has a negative or non-finite weight");
  }
}

void check_label(const PottsProblem& problem, const Eigen::VectorXi& label, const char* what) {
  const auto c = static_cast<int>(problem.data_cost.cols());
  if (label.size() != problem.data_cost.rows())
    throw InvalidInput(std::string("alpha_expansion: ") + what + " has " +
                       std::to_string(label.size()) + " entries for " +
                       std::to_string(problem.data_cost.rows()) + " nodes");
  for (Eigen::Index p = 0; p < label.size(); ++p)
    if (label(p) < 0 || label(p) >= c)
      throw InvalidInput(std::string("alpha_expansion: ") + what + " of node " +
                         std::to_string(p) + " is " + std::to_string(label(p)) +
                         ", outside [0, " + std::to_string(c) + ")");
}

/// The labelling after the optimal expansion of `alpha` from `label` (BVZ 2001, Sec. 4, in the
/// submodular-term construction of Kolmogorov & Zabih 2004). Source side = keep, sink = alpha.
Eigen::VectorXi expand(const PottsProblem& problem, const Eigen::VectorXi& label, int alpha) {
  const auto np = static_cast<int>(problem.data_cost.rows());
  const auto nq = static_cast<int>(problem.edges.rows());
  FlowGraph graph(np, nq, maxflow_error);
  graph.add_node(np);
  // cost0 = cost of keeping, cost1 = cost of switching to alpha.
  Eigen::VectorXd cost0(np), cost1(np);
  for (int p = 0; p < np; ++p) {
    cost0(p) = problem.data_cost(p, label(p));
    cost1(p) = problem.data_cost(p, alpha);
  }
  for (int e = 0; e < nq; ++e) {
    const double w = problem.edge_weight(e);
    if (w == 0.0) continue;
    const int p = problem.edges(e, 0), q = problem.edges(e, 1);
    const double a = label(p) != label(q) ? w : 0.0;  // E(keep, keep)
    const double b = label(p) != alpha ? w : 0.0;     // E(keep, alpha)
    const double c = alpha != label(q) ? w : 0.0;     // E(alpha, keep)
    // E(alpha, alpha) = 0.  E = a + (c - a) x_p + (0 - c) x_q + (b + c - a) (1 - x_p) x_q.
    cost1(p) += c - a;
    cost1(q) -= c;
    const double pair = b + c - a;  // >= 0: Potts is a metric
    if (pair > 0.0) graph.add_edge(p, q, pair, 0.0);
  }
  for (int p = 0; p < np; ++p) {
    // Cutting source->p puts p on the sink side (alpha): that costs cost1.
    const double m = std::min(cost0(p), cost1(p));
    graph.add_tweights(p, cost1(p) - m, cost0(p) - m);
  }
  graph.maxflow();
  Eigen::VectorXi next = label;
  for (int p = 0; p < np; ++p)
    if (graph.what_segment(p, FlowGraph::SOURCE) == FlowGraph::SINK) next(p) = alpha;
  return next;
}

}  // namespace

double potts_energy(const PottsProblem& problem, const Eigen::VectorXi& label) {
  check_label(problem, label, "label");
  double energy = 0.0;
  for (Eigen::Index p = 0; p < label.size(); ++p) energy += problem.data_cost(p, label(p));
  for (Eigen::Index e = 0; e < problem.edges.rows(); ++e)
    if (label(problem.edges(e, 0)) != label(problem.edges(e, 1)))
      energy += problem.edge_weight(e);
  return energy;
}

AlphaExpansionResult alpha_expansion(const PottsProblem& problem,
                                     const AlphaExpansionParams& params) {
  check_problem(problem);
  if (params.max_cycles < 1) throw InvalidInput("alpha_expansion: max_cycles must be >= 1");
  const auto np = static_cast<int>(problem.data_cost.rows());
  const auto nc = static_cast<int>(problem.data_cost.cols());

  AlphaExpansionResult result;
  if (params.initial_label.size() > 0) {
    check_label(problem, params.initial_label, "initial label");
    result.label = params.initial_label;
  } else {
    result.label.resize(np);
    for (int p = 0; p < np; ++p) {
      Eigen::Index best = 0;
      problem.data_cost.row(p).minCoeff(&best);
      result.label(p) = static_cast<int>(best);
    }
  }
  result.energy = potts_energy(problem, result.label);
  if (np == 0 || nc == 1) return result;

  for (int cycle = 0; cycle < params.max_cycles; ++cycle) {
    ++result.cycles;
    bool moved = false;
    for (int alpha = 0; alpha < nc; ++alpha) {
      Eigen::VectorXi next = expand(problem, result.label, alpha);
      const double energy = potts_energy(problem, next);
      if (energy < result.energy - params.tolerance * std::max(1.0, std::abs(result.energy))) {
        result.label = std::move(next);
        result.energy = energy;
        moved = true;
      }
    }
    if (!moved) break;
  }
  return result;
}

}  // namespace cosk
