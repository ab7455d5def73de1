// The single value kernel's top layer after the loop (docs/codegen.md, "The top layer after
// the loop"): the && and || down from the root whose values only the root reads, and so only at
// step 0. The value kernel NAME computes them once, after the sweep, from their operands' values
// at step 0, instead of at every step; the operands whose step-0 value no sweep state holds are
// kept in a state of their own. clang 14 hoists this chain out of the loop itself; g++ 12
// computes it at every step (task 2's margins: 13 % of its time). The batch kernel keeps it in
// the loop: after it, clang 14's SLP-vectorized lanes spill (task 2's margins 1.7x slower).
#pragma once

#include <vector>

#include "kernel_plan.h"
#include "model.h"

namespace tltl {

struct FormulaPlan;

inline bool IsLattice(FormulaOp op) { return op == FormulaOp::kAnd || op == FormulaOp::kOr; }

/// By node id: the nodes of the plan's kernel that read it as an operand (each once).
std::vector<std::vector<NodeId>> FormulaParents(const FormulaPlan& plan);

/// By node id: the root, and the nodes that only top-layer && and || read (`parents`:
/// FormulaParents(plan)).
std::vector<bool> TopLayerNodes(const FormulaPlan& plan,
                                const std::vector<std::vector<NodeId>>& parents);

/// The top layer the single value kernel computes after the loop. Node lists are children
/// first.
struct TopLayer {
  std::vector<bool> skipped;  // by node id: in `after`, so the sweep does not step it
  std::vector<NodeId> after;  // the top layer's && and ||
  // The operands of `after` the sweep computes whose step-0 value no sweep state holds after
  // the loop (ValueIsState): their value at the latest step, in a state of their own.
  std::vector<NodeId> kept;
  StepCost step;  // one step of the value kernel's sweep (the banner's value-kernel line)
  bool used() const { return !after.empty(); }
};

/// The sweep's value of node `id` at a step is a state it keeps between steps (or a
/// constant), so after the loop that state holds its value at step 0: true, false, unbounded
/// F and G, unbounded U and T when rho_max is infinite (T also NaN-covered). The sweep reads
/// those values from the states (RecurrenceEmitter::Val), at every step and after the loop.
bool ValueIsState(const FormulaPlan& plan, NodeId id);

/// The operands of the `after` nodes (a top layer's && and ||) that the sweep computes (not
/// `skipped`) and whose step-0 value no sweep state holds after the loop (ValueIsState),
/// children first: the values a top layer after the loop keeps in states of their own.
std::vector<NodeId> KeptOperands(const FormulaPlan& plan, const std::vector<NodeId>& after,
                                 const std::vector<bool>& skipped);

/// The top layer of a linear formula with one time loop whose value kernels do not take square
/// roots after the sweep (those plan their own top layer, for NAME_batch too: argument_sweep.h);
/// none otherwise.
/// `plan.step` must be planned.
TopLayer PlanTopLayer(const FormulaPlan& plan);

}  // namespace tltl
