// Wide vector reductions (docs/codegen.md, "Wide vectors"): `norm(x)`, `dist(x, c)` and
// `dot(x, y)` of a vector of more than 16 components are chains of `+` over terms of one
// shape (`(s[i] - c_i) * (s[i] - c_i)`, `s[i] * s[j]`). The lowering finds such chains in the
// scalar DAG and plans them as loops over a term template, so the kernels hold one short loop
// instead of one statement per component. The loop adds the terms in the chain's order, so
// the value has the bits of the straight-line code and of the interpreter.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "derivative.h"
#include "model.h"

namespace tltl {

/// A sum of more than this many terms (norm of a vector of 17 components or more) becomes
/// its first term and loops over runs of at least this many terms of one shape; shorter sums
/// (and every golden header's) stay straight-line.
inline constexpr std::size_t kMaxStraightTerms = 16;

/// A leaf of a loop's term template, term k of the loop (k = 0 .. count - 1).
struct LoopLeaf {
  enum Kind {
    kIndexed,  // state component base + k * stride (stride 0: the same component)
    kColumn,   // a constant per term: values[k] (one table, or a literal when all are equal)
    kFixed,    // a value that does not depend on k: scalar node `fixed`, computed before
  };
  Kind kind = kIndexed;
  std::int64_t base = 0, stride = 0;
  std::vector<double> values;
  NodeId fixed = 0;
};

/// One loop: terms [first, first + count) of a chain, each the template `body` evaluated with
/// its kState node i standing for leaves[i].
struct LoopRun {
  std::size_t first = 0, count = 0;
  ScalarGraph body;  // children first; kState(i) is leaf i, constants are themselves
  NodeId root = 0;   // the term's node in `body`
  std::vector<LoopLeaf> leaves;
  std::string table_prefix;  // `detail::vec12_0_`: + leaf index names a column's table
};

/// A chain `t_0 + t_1 + ... + t_{m-1}` (left to right) computed into `a<root>`.
struct Reduction {
  NodeId root = 0;
  std::vector<NodeId> terms;  // t_0 .. t_{m-1}, scalar node ids
  std::vector<LoopRun> runs;  // ascending and disjoint, first >= 1
  std::vector<NodeId> deps;   // the scalar nodes the straight-line code must compute first
  bool reads_state = false;   // some loop reads the state row
};

/// The wide reductions among a kernel's scalars and the straight-line rest.
struct VectorLoops {
  std::map<NodeId, Reduction> by_root;
  std::vector<NodeId> scalars;  // the scalars computed straight-line (and the chain roots)
};

/// Plans the loops of the scalar nodes `scalars` (children first) that the atoms with
/// margins `margins` need.
VectorLoops PlanVectorLoops(const ScalarGraph& graph, const std::vector<NodeId>& scalars,
                            const std::vector<NodeId>& margins);

/// Statements the kernels emit per time step for these scalars (the limit of lower.h).
std::size_t EmittedStatements(const ScalarGraph& graph, const VectorLoops& loops);

/// The naming of loop `run` inside its loop over k: values `eN`, adjoints `deN`, leaves
/// `s[b + k]`, the tables or literals, and the fixed nodes' `aN`, `dN` outside (`grad` names
/// the gradient array).
ScalarNaming LoopNaming(const ScalarGraph& graph, const LoopRun& run, const std::string& grad);

/// The lines that compute reduction `r` into `double a<root>`: t_0, then each straight term
/// and each loop, in the chain's order (`expr` prints a scalar node's expression).
std::vector<std::string> ReductionForward(const ScalarGraph& graph, const Reduction& r);

/// The tables of constants the loops of `r` read, at namespace scope (in namespace detail).
std::vector<std::string> ReductionTables(const Reduction& r);

}  // namespace tltl
