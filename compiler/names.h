// The names table: the one owner of every identifier a spec puts into C++ — the namespace,
// each formula's kernels and `detail::` helpers, the spec's constants (`constants::NAME`),
// the header's own declarations, and the local
// variables of the kernels (one prefix per role, followed by a node id). CheckNames is the
// back end's check, run by `tltlc check` and `tltlc emit` before any text is written: names
// that would collide with each other, with C++ keywords or reserved identifiers or with the
// standard macros, and a namespace that cannot be one, are errors at the offending name.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "diagnostics.h"
#include "model.h"

namespace tltl {

/// The roles of a kernel's local variables. Each has its own prefix (no prefix contains a
/// digit or is another prefix followed by digits, so `prefix + id` names never collide).
enum class Role {
  kArith,       // a12: a scalar node's value at the current step
  kAtom,        // p3: an atom's robustness (margin / scale)
  kLeaf,        // l3: an atom's value with its derivative code (generic evaluation)
  kLaneArith,   // lane_a12: a scalar node's value in every lane (the batch kernel's roots)
  kValue,       // f7: a formula node's value at the current step
  kAccum,       // g7: the running max/min of an unbounded F/G
  kNext,        // x7: X's operand one step later
  kShift,       // b7: a window's shift buffer, or a van Herk block
  kShiftRight,  // c7: the right operand's shift buffer of a bounded U
  kRing,        // d7: a van Herk window's ring of delayed values (F[l,h] with l > 0)
  kRun,         // run7: a running reduction
  kWindow,      // w7: a van Herk window's reduction at the current step
  kPos,         // pos7: a step's position in its van Herk block
  kScan,        // r7: a scanned window's reduction
  kUntil,       // u7: rho(p U q) at the step after the current one
  kUntilStep,   // v7: U's value without the current step's right operand
  kThenMax,     // tm7: T's running max of the right operand
  kThenValue,   // tv7: T's value without the current step
  kColumn,      // c7: a node's column of window values (column evaluation)
  kStepValues,  // t7: a window-independent node's value per step (column evaluation)
  kMatrix,      // m7: a U/T's matrix of left-operand reductions (column evaluation)
  kMatrixRow,   // row7: one row of that matrix
  kLowBound,    // lo7: a clamped lower time bound, min(l, n) (huge bounds)
  kHighBound,   // hi7: a clamped upper time bound, min(h, n)
  kWidthBound,  // wd7: a clamped van Herk block width, min(h - l + 1, n)
  kMonitor,     // mon7: a quantity of the online monitor (a member)
  kBlockAtom,   // blk_p3: an atom's values over a block of steps (the single sweep)
  kBlockArith,  // blk_a12: a scalar node's values over a block (square roots and carried)
  kArgument,    // q3: atom 3's square-root argument at the current step (argument_sweep.h)
  kArgValue,    // qf7: a formula node's value on arguments (&&, ||) at the current step
  kArgAccum,    // qg7: an unbounded F/G's running min/max of arguments
  kChannel,     // qh2: channel 2's running min/max of arguments (a hoisted F/G, one atom)
  kKept,   // kept7: an operand's value at the latest step (step 0 at the end) for the top layer
  kFinal,  // fin7: a top-layer node's value, after the loop
};

/// `prefix + id` for a local of role `role`.
std::string LocalName(Role role, NodeId id);
/// The prefix of a role (for tests and docs).
std::string_view RolePrefix(Role role);

/// The identifiers of one formula's kernels.
struct KernelNames {
  std::string value;           // NAME: the exact kernel
  std::string work_size;       // NAME_work_size
  std::string batch;           // NAME_batch
  std::string grad;            // NAME_grad
  std::string grad_work_size;  // NAME_grad_work_size
  std::string smooth;          // NAME_smooth
  std::string smooth_grad;     // NAME_smooth_grad
  std::string spec;            // NAME_spec
  std::string signal;          // NAME_signal: rho(NAME, t, n-1) for every t
  std::string signal_batch;    // NAME_signal_batch
  std::string prefix;          // NAME_prefix: rho(NAME, 0, t) for every t
  std::string prefix_batch;    // NAME_prefix_batch
  std::string monitor;         // NAME_monitor: the online monitor (a struct)
  std::string explain;         // NAME_explain: the value and its witness
  // In namespace detail:
  std::string lanes;      // NAME_lanes: one 8-lane sweep of the batch kernel
  std::string eval;       // NAME_eval: the generic evaluation (gradient and smooth kernels)
  std::string vjp;        // NAME_vjp: the atoms' vector-Jacobian product
  std::string ops;        // NAME_ops: the tape length
  std::string eval_size;  // NAME_eval_size: the generic evaluation's work memory
  // (A formula with pre-passes also has detail::NAME_preK and NAME_preK_gv, K = 0, 1, ...:
  // emit_kernels.cc, PreName. They end in a digit or `_gv`, as no other name in namespace
  // detail does, so they collide with nothing the table holds.)
};

/// Every identifier of a spec's header.
class Names {
 public:
  Names(const Model& model, std::string ns);

  const std::string& ns() const { return ns_; }
  /// The kernels of formula `index` (as in model.outputs).
  const KernelNames& kernel(std::size_t index) const { return kernels_[index]; }
  /// `::ns::name`.
  std::string Qualified(std::string_view name) const;

  /// One identifier of the header, with its scope and what it is (for messages).
  struct Entry {
    std::string name;
    bool in_detail = false;     // in namespace detail
    int formula = -1;           // the formula it belongs to (index in model.outputs), or -1
    std::string what;           // "the gradient's work size"
    bool in_constants = false;  // in namespace constants
    int constant = -1;          // the constant it is (index in model.constants), or -1
  };
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  void AddHeaderNames();
  void AddFormula(std::size_t index, const std::string& name);
  void AddConstant(std::size_t index, const std::string& name);

  std::string ns_;
  std::vector<KernelNames> kernels_;
  std::vector<Entry> entries_;
};

/// The back end's name check: every collision among the header's identifiers, and every one
/// that is a C++ keyword, a reserved identifier or a standard macro, is reported at the formula
/// (or constant, or spec name) that produces it, with a note naming what it collides with. `ns` is
/// the header's namespace (the spec's name or `--namespace`). Returns false when there were errors.
bool CheckNames(const Model& model, const std::string& ns, Diagnostics& diags);

/// True for the macros of the C and C++ standard libraries (and the GNU dialect's `unix`,
/// `linux`) that would replace an identifier of the header.
bool IsStandardMacro(std::string_view name);

}  // namespace tltl
