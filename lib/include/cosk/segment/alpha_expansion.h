#pragma once
/// \file
/// Multi-label energy minimisation with Potts smoothness by alpha-expansion moves, each move an
/// exact binary min-cut (Boykov, Veksler, Zabih, "Fast approximate energy minimization via graph
/// cuts", TPAMI 2001; max-flow of Boykov & Kolmogorov, TPAMI 2004).

#include <cosk/core/types.h>

#include <Eigen/Core>

namespace cosk {

/// A labelling problem: E(l) = sum_p D(p, l_p) + sum_{(p,q)} w_pq [l_p != l_q].
struct PottsProblem {
  Eigen::MatrixXd data_cost;    ///< `#P x C` cost of giving node p label l (finite)
  MatX2i edges;                 ///< `#Q x 2` node pairs (p, q), p != q, in [0, #P)
  Eigen::VectorXd edge_weight;  ///< `#Q` Potts weight of each pair (finite, >= 0)
};

struct AlphaExpansionParams {
  int max_cycles = 50;           ///< maximum sweeps over all labels (count)
  Eigen::VectorXi initial_label{};///< `#P` start labelling in [0, C); empty: per-node argmin
                                  ///< of the data cost (ties to the lowest label)
  double tolerance = 1e-12;      ///< a move is taken only if it lowers the energy by more than
                                  ///< tolerance * max(1, |E|) (relative, unitless)
};

struct AlphaExpansionResult {
  Eigen::VectorXi label;  ///< `#P` label of every node in [0, C)
  double energy = 0.0;    ///< E(label)
  int cycles = 0;         ///< sweeps over the labels run (the last one made no move)
};

/// Minimises a Potts energy by alpha-expansion: labels are visited in ascending order, each
/// expansion solved exactly by a min-cut, sweeps repeated until no expansion lowers the energy.
/// The result is within a factor 2 of the global optimum (BVZ 2001, Thm. 6.1) and is
/// deterministic.
/// \throws InvalidInput on inconsistent sizes, out-of-range indices, non-finite costs, negative
///         weights, or a bad initial labelling.
/// \throws SolverError if the max-flow fails (out of memory).
AlphaExpansionResult alpha_expansion(const PottsProblem& problem,
                                     const AlphaExpansionParams& params = {});

/// E(label) of a Potts problem, summed in a fixed order (nodes, then edges).
/// \throws InvalidInput when `label` has the wrong size or a label out of [0, C).
double potts_energy(const PottsProblem& problem, const Eigen::VectorXi& label);

}  // namespace cosk
