// The square roots after the sweep (docs/codegen.md, "Square roots after the sweep"): where
// the value kernels (NAME, NAME_batch) may sweep a distance atom's squared distance instead of
// its robustness and take the square root once, after the loop. An atom `dist(x, c) < r` is
// h(E) for E = |x - c|^2 and h(E) = (r - sqrt(E)) / scale, a monotone function (decreasing
// here); min and max commute with a monotone function exactly, in floating point too
// (correctly rounded sqrt, -, * are monotone), so G p = min_t h(E_t) = h(max_t E_t), bit for
// bit. That holds below the formula's top layer (its &&, || down from the root, whose values
// the kernel needs at step 0 only), for unbounded F and G over one atom (and && / || of its
// own values), and for G over a conjunction (F over a disjunction), which distributes: G (p
// && q) = G p && G q.
#pragma once

#include <vector>

#include "kernel_plan.h"
#include "model.h"

namespace tltl {

struct FormulaPlan;

/// What the value kernel sweeps on square-root arguments, and what it computes after the loop.
/// Every formula node list is children first.
struct ArgumentSweep {
  bool used = false;
  // By formula node id: the value kernel's sweep does not step it (RecurrenceEmitter): it is
  // computed on arguments, or after the loop.
  std::vector<bool> skipped;
  // The nodes computed on one atom's square-root argument at every step: the atom itself,
  // unbounded F/G and &&/|| over its values.
  std::vector<NodeId> arg_nodes;
  std::vector<bool> arg_max;  // by node id: on arguments, its min/max is a max
  // One running min/max of a hoisted node over the leaves of one atom.
  struct Channel {
    NodeId node = 0;  // the hoisted F/G
    NodeId atom = 0;  // the atom index
    bool max = false;
    std::vector<NodeId> leaves;  // arg_nodes combined into it at every step
  };
  std::vector<Channel> channels;
  std::vector<NodeId> hoisted;  // F/G computed after the loop from their channels
  std::vector<NodeId> after;    // the top layer's && and ||, after the loop
  // The operands of `after` the sweep computes whose step-0 value no sweep state holds
  // (top_layer.h, ValueIsState): their value at the latest step, in a state of their own.
  std::vector<NodeId> kept;
  // By atom index: swept on its square root's argument only (no root in the sweep), and that
  // root's scalar node.
  std::vector<bool> arg_only;
  std::vector<NodeId> root_of;
  // What the block loops still compute (emit_kernels.cc, BlockAtoms): the atoms the sweep
  // reads as robustness values, ascending; by scalar id, the statements they and the arguments
  // need; the roots taken; whether the first and the second block loop read the state row.
  std::vector<NodeId> atoms;
  std::vector<bool> needed;
  std::vector<NodeId> roots;
  bool reads_state_before = false, reads_state_after = false;
  // One step of the value kernel's sweep as emitted (the banner's value-kernel line), and the
  // square roots after the loop (one per channel).
  StepCost step;
  int roots_after = 0;
};

/// Plans the square roots after the sweep for `plan` (a linear formula with atoms in blocks);
/// `used` is false when no node qualifies.
ArgumentSweep PlanArgumentSweep(const Model& model, const FormulaPlan& plan);

}  // namespace tltl
