// Plans one formula's kernel: which formula and scalar nodes it needs, which nodes do not
// depend on the window's end (so one value per time step serves every window), whether the
// formula runs in one linear backward sweep or needs the quadratic column evaluation, and
// what one time step costs.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "model.h"

namespace tltl {

enum class KernelClass {
  kLinear,     // one backward sweep: O(N * |phi|) time, O(|phi|) state, no work memory
  kQuadratic,  // column by column: O(N^2 * |phi|) time, O(N * |phi|) work memory
  kCubic,      // as quadratic, and some U/T has temporal operands on both sides (or bounds
               // with a temporal left operand): O(N^3) time, O(N^2) work memory
};

/// Operation counts of one time step of the linear sweep (per trajectory). PlanKernel fills in
/// the atoms' arithmetic; the code generator adds the formula recurrences it emits.
struct StepCost {
  int sqrt = 0;
  int minmax = 0;          // min and max, in arithmetic and in the formula recurrences
  int addsub = 0;          // + - and negation
  int muldiv = 0;          // * / and squares, scaling included
  int transcendental = 0;  // exp log sin cos tan atan2 pow abs
  int state_doubles = 0;   // doubles the sweep keeps between steps
};

struct KernelPlan {
  NodeId root = 0;
  std::vector<NodeId> nodes;    // formula nodes the root reaches, children first
  std::vector<NodeId> atoms;    // atom indices used, ascending
  std::vector<NodeId> scalars;  // scalar nodes the atoms need, children first
  // By formula node id: one value per time step, whatever the window's end: no future
  // operator below (past operators are allowed: on the window [0, e] their value at a step
  // does not depend on e), and every S's left operand past-safe.
  std::vector<bool> window_independent;
  std::vector<bool> left_safe;  // by formula node id: a U/T left operand the sweep handles
  std::vector<bool> past_safe;  // by formula node id: an S left operand the forward pass handles
  // By formula node id: window-independent with a past operator below (state formulas and past
  // operators over them): its value at a row is known once that row has arrived, so the
  // monitor treats it as a state formula (docs/codegen.md, "Past-time operators").
  std::vector<bool> stepped;
  // By formula node id: an S (or T's mirror) whose values at every row a pre-pass computes
  // through its own time mirror, read by this kernel as a window-independent leaf
  // (docs/codegen.md, "Pre-evaluated sub-formulas"); the nodes only it reaches are not
  // planned, except the window-independent ones.
  std::vector<bool> pre_evaluated;
  // Those of them evaluated once per window end (read on windows that end before the
  // trajectory does, with a future operator in them): column nodes; the others are
  // window-independent.
  std::vector<bool> pre_per_column;
  bool has_past = false;  // a past operator is reachable
  // Empty, or why the kernels cannot evaluate the formula's past operators (an S whose left
  // operand reads before the window's start); `tltlc check` and `emit` report it.
  std::string past_unsupported;
  KernelClass kind = KernelClass::kLinear;
  StepCost cost;
  bool reads_state = false;
};

/// Adds one statement of scalar op `op` to a step's counts (constants and state reads count
/// nothing).
void CountScalarOp(ScalarOp op, StepCost& cost);

/// Plans the kernel of the formula rooted at `root`; `pre_evaluated` and `per_column` (by
/// node id, or empty): the nodes a pre-pass computes (KernelPlan::pre_evaluated) and those it
/// computes once per window end.
KernelPlan PlanKernel(const Model& model, NodeId root, const std::vector<bool>& pre_evaluated = {},
                      const std::vector<bool>& per_column = {});

/// "linear", "quadratic" or "cubic", with the time and memory it costs, for headers and docs.
std::string DescribeClass(KernelClass kind);

/// Largest bounded-operator buffer (in doubles, over all bounded operators of a formula) the
/// linear kernel keeps on the stack; beyond it the buffers live in caller work memory.
inline constexpr std::int64_t kMaxStackBuffer = 512;

}  // namespace tltl
