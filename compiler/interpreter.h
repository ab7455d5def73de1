// The reference interpreter: a direct, memoized transcription of the TLTL robustness
// semantics (docs/language.md). Clarity over speed: it is the oracle the generated kernels
// are tested against.
#pragma once

#include <cstddef>
#include <unordered_map>
#include <vector>

#include "model.h"

namespace tltl {

/// Why a formula has its value: the atom value the min/max recurrences select (the path the
/// subgradient follows; ties go to the first operand: the earlier step, the left operand).
struct Witness {
  bool found = false;        // false: the value is a constant (true, false, an empty window)
  NodeId atom = 0;           // the atom
  std::size_t step = 0;      // the step it is read at
  bool negated = false;      // the value is minus the atom's value
  std::vector<NodeId> path;  // the formula nodes from the root down to the atom
};

class Interpreter {
 public:
  /// `states` holds `n` rows of `model.state_dim` values, row-major; it must outlive this.
  Interpreter(const Model& model, const double* states, std::size_t n);

  /// rho(formula, 0, n-1); NaN when n == 0.
  double Robustness(NodeId formula);
  /// rho(formula, a, e) for 0 <= a <= e < n: the window s_a .. s_e, both ends included
  /// (evaluated at its first position, rho(formula, a, a, e)).
  double Robustness(NodeId formula, std::size_t a, std::size_t e);
  /// rho(formula, t, a, e) for 0 <= a <= t <= e < n: position t of the window [a, e].
  double RobustnessAt(NodeId formula, std::size_t t, std::size_t a, std::size_t e);
  /// The robustness signal: [t] = rho(formula, t, n-1), the suffix that starts at step t.
  std::vector<double> Signal(NodeId formula);
  /// The prefix robustness: [t] = rho(formula, 0, t), as if the trajectory ended at step t.
  std::vector<double> Prefix(NodeId formula);
  /// The witness of rho(formula, 0, n-1) (found == false when n == 0 or the value is NaN).
  Witness Explain(NodeId formula);
  /// The value of atom `atom` (margin / scale) at step t.
  double AtomValue(NodeId atom, std::size_t t) const { return atoms_[atom * n_ + t]; }

 private:
  // rho(node, t, a, e): position t of the window [a, e] (docs/language.md).
  double Rho(NodeId id, std::int64_t t, std::int64_t a, std::int64_t e);
  double Compute(NodeId id, std::int64_t t, std::int64_t a, std::int64_t e);
  // Follows the selected operand of node `id` at t on [a, e] down to an atom.
  void Follow(NodeId id, std::int64_t t, std::int64_t a, std::int64_t e, bool negated, Witness& w);

  const Model& model_;
  std::size_t n_;
  double rho_max_;
  std::vector<double> atoms_;  // atoms_[atom * n + t]
  // Memo of rho(node, t, a, e) for every node but the leaves. A node without past operators
  // does not depend on a, one without future operators not on e: those have two indices,
  // in dense tables (with a "known" flag) while nodes * (n+1)^2 <= kMaxDenseSlots (about
  // 38 MB), otherwise in hash maps per node holding only the windows evaluated. A node with
  // both kinds always uses the hash map (three indices).
  static constexpr double kMaxDenseSlots = 1 << 22;
  bool dense_ = false;
  std::vector<std::vector<double>> dense_values_;
  std::vector<std::vector<char>> dense_known_;
  std::vector<std::unordered_map<std::uint64_t, double>> memo_;
};

/// Evaluates every scalar node of `model.arith` on one state row.
std::vector<double> EvalScalars(const Model& model, const double* row);

}  // namespace tltl
