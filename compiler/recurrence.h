// The one recurrence emitter: the min/max recurrences of every formula operator (the linear
// sweep's step and the column evaluation, docs/codegen.md), written once against an Algebra
// that spells the value type, constants, min/max, negation, buffer access and lane state.
// Its instances are the exact single-trajectory kernel (ExactAlgebra), the 8-lane batch
// kernel (LaneAlgebra) and the generic evaluation behind the gradient, smooth and smooth-
// gradient kernels (GenericAlgebra: values with derivative codes, min/max of a context).
// Adding an operator means adding it here (and to the interpreter); every kernel kind gets it.
#pragma once

#include <functional>
#include <string>

#include "code_writer.h"
#include "lower.h"
#include "model.h"
#include "names.h"

namespace tltl {

/// A buffer's length or offset in values: a constant plus run-time terms (the clamped bounds
/// of huge time bounds, `wd5 + lo5`), or only a constant.
struct Extent {
  std::int64_t constant = 0;
  std::string terms;  // empty, or a sum of size_t variables
  /// `factor` times the extent: `12`, `wd5 + 2`, `2 * (wd5 + 2)`.
  std::string Cpp(std::int64_t factor = 1) const;
  bool IsZero() const { return constant == 0 && terms.empty(); }
  void Add(const Extent& other);
};

/// How one kernel kind spells values. Stateless: every method only returns text (or writes
/// declarations to the given writer).
class Algebra {
 public:
  virtual ~Algebra() = default;
  /// The C++ type of a value (`double`, `gv`).
  virtual std::string Type() const = 0;
  /// A constant: `c` is `detail::rho_max`, `-detail::inf`, `0.0`...
  virtual std::string Const(const std::string& c) const = 0;
  /// min/max of two values; `fast`: the plain one-instruction form (NaN-covered nodes).
  virtual std::string Min(const std::string& a, const std::string& b, bool fast) const = 0;
  virtual std::string Max(const std::string& a, const std::string& b, bool fast) const = 0;
  virtual std::string Neg(const std::string& a) const = 0;
  /// Atom j's value at the current step (a double `p{j}` or a leaf).
  virtual std::string Atom(NodeId atom) const = 0;
  /// A persistent per-trajectory scalar (`g5`, or `g5[l]` in lanes).
  virtual std::string State(const std::string& var) const = 0;
  /// Element k of a buffer, and the statement that sets it.
  virtual std::string Get(const std::string& buf, const std::string& k) const = 0;
  virtual std::string Set(const std::string& buf, const std::string& k,
                          const std::string& v) const = 0;
  /// Declares a persistent scalar with its initial value.
  virtual void DeclareState(CodeWriter& code, const std::string& var,
                            const std::string& init) const = 0;
  /// Declares a sweep buffer of `size` values at `offset` values into the work memory (or on
  /// the stack when `stack`; then both are constants), every element `init`.
  virtual void DeclareBuffer(CodeWriter& code, const std::string& var, const Extent& size,
                             const Extent& offset, bool stack, const std::string& init) const = 0;
  /// Binds column array `index` (n values) and matrix `index` (n(n+1)/2 values) of the work
  /// memory, after `arrays` arrays.
  virtual void BindArray(CodeWriter& code, const std::string& var, std::size_t index) const = 0;
  virtual void BindMatrix(CodeWriter& code, const std::string& var, std::size_t index,
                          std::size_t arrays) const = 0;
  /// Binds `row` to the part of matrix `matrix` that starts `offset` values in.
  virtual void BindRow(CodeWriter& code, const std::string& row, const std::string& matrix,
                       const std::string& offset) const = 0;
  /// True for the batch kernel: block ends run in a loop over the lanes.
  virtual bool Lanes() const { return false; }
  /// True for the exact kernels (single and batch): min/max return one of their operands'
  /// values, so op(a, identity) is `a`, bit for bit (not so the soft min/max).
  virtual bool Exact() const { return false; }
  /// A result as the kernel returns it: exact kernels add 0.0, so that a zero is +0.0
  /// whichever operand a min/max selected (every exact kernel kind then returns the same bits).
  virtual std::string Result(const std::string& v) const { return v; }
};

/// The exact single-trajectory kernel: doubles, detail::min/max.
class ExactAlgebra : public Algebra {
 public:
  std::string Type() const override { return "double"; }
  std::string Result(const std::string& v) const override { return v + " + 0.0"; }
  bool Exact() const override { return true; }
  std::string Const(const std::string& c) const override;
  std::string Min(const std::string& a, const std::string& b, bool fast) const override;
  std::string Max(const std::string& a, const std::string& b, bool fast) const override;
  std::string Neg(const std::string& a) const override { return "-" + a; }
  std::string Atom(NodeId atom) const override { return LocalName(Role::kAtom, atom); }
  std::string State(const std::string& var) const override { return var; }
  std::string Get(const std::string& buf, const std::string& k) const override;
  std::string Set(const std::string& buf, const std::string& k,
                  const std::string& v) const override;
  void DeclareState(CodeWriter& code, const std::string& var,
                    const std::string& init) const override;
  void DeclareBuffer(CodeWriter& code, const std::string& var, const Extent& size,
                     const Extent& offset, bool stack, const std::string& init) const override;
  void BindArray(CodeWriter& code, const std::string& var, std::size_t index) const override;
  void BindMatrix(CodeWriter& code, const std::string& var, std::size_t index,
                  std::size_t arrays) const override;
  void BindRow(CodeWriter& code, const std::string& row, const std::string& matrix,
               const std::string& offset) const override;
};

/// The batch kernel: 8 trajectories, one per lane `l`; state and buffers are lane arrays.
class LaneAlgebra : public ExactAlgebra {
 public:
  static constexpr int kLanes = 8;
  std::string State(const std::string& var) const override { return var + "[l]"; }
  std::string Get(const std::string& buf, const std::string& k) const override;
  std::string Set(const std::string& buf, const std::string& k,
                  const std::string& v) const override;
  void DeclareState(CodeWriter& code, const std::string& var,
                    const std::string& init) const override;
  void DeclareBuffer(CodeWriter& code, const std::string& var, const Extent& size,
                     const Extent& offset, bool stack, const std::string& init) const override;
  bool Lanes() const override { return true; }
};

/// The generic evaluation `detail::NAME_eval<C>`: values `gv` (value and derivative code),
/// min/max of the context `cx` (hard_ctx, soft_ctx, tape_ctx), buffers `gbuf`.
class GenericAlgebra : public Algebra {
 public:
  std::string Type() const override { return "gv"; }
  std::string Const(const std::string& c) const override { return "cx.cst(" + c + ")"; }
  std::string Min(const std::string& a, const std::string& b, bool fast) const override;
  std::string Max(const std::string& a, const std::string& b, bool fast) const override;
  std::string Neg(const std::string& a) const override { return "cx.neg(" + a + ")"; }
  std::string Atom(NodeId atom) const override { return LocalName(Role::kLeaf, atom); }
  std::string State(const std::string& var) const override { return var; }
  std::string Get(const std::string& buf, const std::string& k) const override;
  std::string Set(const std::string& buf, const std::string& k,
                  const std::string& v) const override;
  void DeclareState(CodeWriter& code, const std::string& var,
                    const std::string& init) const override;
  void DeclareBuffer(CodeWriter& code, const std::string& var, const Extent& size,
                     const Extent& offset, bool stack, const std::string& init) const override;
  void BindArray(CodeWriter& code, const std::string& var, std::size_t index) const override;
  void BindMatrix(CodeWriter& code, const std::string& var, std::size_t index,
                  std::size_t arrays) const override;
  void BindRow(CodeWriter& code, const std::string& row, const std::string& matrix,
               const std::string& offset) const override;
};

/// What the column evaluation gives its caller: `return` of the root's value on [0, n-1], or
/// `out[a]` = its value on [a, n-1] for every a (the signal), or `out[e]` = its value on [0, e]
/// for every e (the prefix robustness), or `pre_out[row]` = its value at every row on [0, n-1]
/// (a pre-pass, lower.h, PrePass; `pre_out` bound by the caller).
enum class ColumnOutput { kValue, kSignal, kPrefix, kRows };

/// Prints a formula's recurrences with one algebra. Holds no state that changes while it
/// prints: every decision is the plan's.
class RecurrenceEmitter {
 public:
  /// Prints time loop `pass` of the plan (lower.h, FormulaPlan::passes); by default the sweep.
  /// A forward loop runs the past operators' mirrors in mirrored time: its step `i` is row
  /// `n - 1 - i`.
  RecurrenceEmitter(const Model& model, const FormulaPlan& plan, const Algebra& algebra,
                    CodeWriter& code, std::size_t pass = kSweep)
      : model_(model),
        plan_(plan),
        al_(algebra),
        code_(code),
        pass_(pass == kSweep ? plan.passes.size() - 1 : pass),
        loop_(plan.passes[pass_]) {}
  static constexpr std::size_t kSweep = ~std::size_t{0};

  /// The persistent state of every loop (declarations and initial values), and the arrays of
  /// stored values after the buffers.
  void SweepState() const;
  /// The loop's stores of the current row's values (`tK[n - 1 - i] = ...`).
  void Store() const;
  /// The NaN flag's update from the current step's atoms (when the plan flags atoms).
  void NanFlagUpdate() const;
  /// One step of the backward sweep at time index `i` (atoms already computed): every
  /// node's recurrence children-first, then X's memory of its operand.
  void Step() const;
  /// The van Herk block ends after a step (inside the time loop, after the lane loop).
  void BlockEnds() const;
  /// The root's value at the current step.
  std::string RootValue() const { return Val(plan_.kernel.root); }
  /// Node `id`'s value at the current step.
  std::string Value(NodeId id) const { return Val(id); }
  /// The value kernel's square roots after the sweep (argument_sweep.h): its skipped nodes
  /// get no state and no step, and the NaN flag checks its arguments-only atoms' arguments.
  void SweepArguments(const ArgumentSweep* args) {
    args_ = args;
    skipped_ = args != nullptr ? &args->skipped : nullptr;
  }
  /// The value kernel's top layer after the loop (top_layer.h): its nodes get no step.
  void SkipTopLayer(const TopLayer& top) { skipped_ = &top.skipped; }

  /// The column evaluation: the work bindings, the window-independent values per step (the
  /// atoms at row `s` from `atoms()`), every column, and `return` of the root's value.
  /// `head` runs inside the per-step loop before the atoms (the state row pointer).
  /// `pre_column(id)` prints the call of a pre-pass that evaluates node `id` once per window
  /// end into its column (lower.h, PrePass::per_column).
  void Columns(const std::function<void()>& atoms, ColumnOutput output = ColumnOutput::kValue,
               const std::function<void(NodeId)>& pre_column = {}) const;

 private:
  // The back end's view: past operators as their mirrors (lower.h, FormulaPlan::graph).
  const FormulaNode& Node(NodeId id) const { return plan_.graph[id]; }
  // Node `id` is computed in this emitter's loop.
  bool InLoop(NodeId id) const { return loop_.in[id] && !Skipped(id); }
  bool Skipped(NodeId id) const { return skipped_ != nullptr && (*skipped_)[id]; }
  std::string Val(NodeId id) const;
  std::string Op(bool max, const std::string& a, const std::string& b, bool fast) const {
    return max ? al_.Max(a, b, fast) : al_.Min(a, b, fast);
  }
  void StepNode(NodeId id) const;
  void VanHerkStep(NodeId id) const;
  void Shift(const std::string& buf, const std::string& hi, const std::string& value) const;
  // A bounded node's lower bound, upper bound and van Herk width as the kernel spells them:
  // the constants, or the clamped run-time values (lower.h, NodePlan::clamped).
  std::string Lo(NodeId id) const;
  std::string Hi(NodeId id) const;
  std::string Width(NodeId id) const;
  std::string CVal(NodeId id, const std::string& a) const;
  // A past-time node's value at step `i` (a loop variable counting up) into `out[i]`, from
  // its operands' values at `i` and before: the column evaluation's window-independent
  // values, and its columns. `w`: an unbounded S's running value (T's mirror: `w` and
  // `w_max`), declared by the caller.
  void PastStep(NodeId id, const std::string& out, const std::string& i,
                const std::string& w) const;
  void Column(NodeId id, const std::function<void(NodeId)>& pre_column) const;
  void UntilColumn(NodeId id) const;

  const Model& model_;
  const FormulaPlan& plan_;
  const Algebra& al_;
  CodeWriter& code_;
  std::size_t pass_;
  const TimePass& loop_;
  const ArgumentSweep* args_ = nullptr;
  const std::vector<bool>* skipped_ = nullptr;  // by node id: not stepped (args_ or top layer)
};

}  // namespace tltl
