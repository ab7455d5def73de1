// What the reference interpreter will cost on a trajectory of n steps, estimated before it
// runs from the recurrences it evaluates, so that `tltlc eval` can refuse a run that would
// take minutes or exhaust memory instead of appearing to hang.
#pragma once

#include <cstddef>
#include <vector>

#include "model.h"

namespace tltl {

struct InterpreterCost {
  double operations = 0;  // memoized subformula evaluations and loop steps, summed over the run
  double memo_bytes = 0;  // the memo tables of every windowed node
};

/// Which windows of the root `tltlc eval` asks for: [0, n-1] (the value), every suffix
/// [t, n-1] (`--signal`) or every prefix [0, t] (`--prefix`).
enum class RootWindows { kWhole, kSuffixes, kPrefixes };

/// The cost of evaluating every formula in `roots` on one n-step trajectory with one
/// Interpreter (which shares its memo between them). Every node is evaluated on a set of
/// windows fixed by where it sits: the root on [0, n-1]; below F, G, X and the right of U/T
/// on every suffix [t, n-1] (n windows); below the left of U/T on every window [a, e]
/// (n^2/2). Per window of L steps, F and G cost L child reads (their bound's width if
/// bounded), U and T L^2/2, the rest a constant, so nested U cost ~n^4/24. With `windows`
/// the suffixes, the roots are evaluated on n suffixes; with the prefixes on n prefixes, and
/// then what sits below a temporal operator on every window.
InterpreterCost EstimateInterpreterCost(const Model& model, const std::vector<NodeId>& roots,
                                        std::size_t n, RootWindows windows = RootWindows::kWhole);

/// Limits beyond which `tltlc eval` stops with an error (`--no-limit` overrides them):
/// about half a minute of work (an operation takes about 20 ns: 700 steps of a right-nested
/// `U` chain, 1.2e8 operations, run in 2.2 s), and 2 GiB of memo tables.
inline constexpr double kMaxInterpreterOperations = 1.5e9;
inline constexpr double kMaxInterpreterMemoBytes = 2.0 * (1 << 30);

}  // namespace tltl
