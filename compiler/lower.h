// The lowering step of the back end: every decision about a formula's kernels, made once and
// before anything is printed. Per formula node: the recurrence it runs, its window algorithm
// (scan or van Herk), its NaN policy (plain min/max under the NaN flag, or propagating), its
// buffers and their sizes, and what one time step costs. Per formula: the kernel class, the
// NaN-flagged atoms, the batch kernel's square-root split, the work-memory layout, the
// gradient tape's length and the smoothing bound. The printers (recurrence.cc, emit_*.cc)
// read this plan and decide nothing themselves; the banner's cost line is the plan's.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "argument_sweep.h"
#include "horizon.h"
#include "kernel_plan.h"
#include "model.h"
#include "monitor.h"
#include "reduction.h"
#include "top_layer.h"

namespace tltl {

/// How the linear sweep reduces a bounded F/G window.
enum class WindowAlgo {
  kNone,     // not a bounded F/G
  kScan,     // a shift buffer of hi + 1 values, reduced over [lo, hi] every step
  kVanHerk,  // van Herk/Gil-Werman blocks of the width: 3 min/max per step, any width
};

/// A polynomial in n with integer coefficients (work sizes, tape lengths), printed as C++.
/// Besides powers of n it has terms n^p * min(n, K) for a time bound K: sizes of windows that
/// the kernels clamp to the trajectory's length (docs/codegen.md, "Huge time bounds").
struct Poly {
  std::map<int, std::int64_t> coef;  // power -> coefficient
  std::int64_t tri = 0;              // times n (n + 1) / 2
  // (power p, bound K) -> coefficient of n^p * min(n, K)
  std::map<std::pair<int, std::int64_t>, std::int64_t> clamped;
  void Add(int power, std::int64_t c) {
    if (c != 0) coef[power] += c;
  }
  /// Adds c * n^power * min(n, bound); for a small bound, c * bound * n^power (an upper bound).
  void AddClamped(int power, std::int64_t bound, std::int64_t c) {
    if (bound <= kSmallClamp) {
      Add(power, c * bound);
    } else if (c != 0) {
      clamped[{power, bound}] += c;
    }
  }
  static constexpr std::int64_t kSmallClamp = 16;
  /// Adds `factor` times `other`.
  void AddScaled(const Poly& other, std::int64_t factor);
  /// Each coefficient the larger of its own and `other`'s: for polynomials with non-negative
  /// coefficients, an upper bound of both at every n >= 0.
  void AtLeast(const Poly& other);
  /// An upper bound of n times the polynomial (for n >= 1).
  Poly TimesN() const;
  /// `3 * n + 2 * (n * (n + 1) / 2)`, or `0`; `n` is the variable's name. A clamped term is
  /// `(n < K ? n : K)` (no <algorithm> needed).
  std::string Cpp(const std::string& n = "n") const;
  /// The same for a reader: `2 * min(n, 1000000000) + 3`.
  std::string Text() const;
  bool IsConstant() const;
  /// The value at n (as a long double, so that it does not wrap).
  long double At(long double n) const;
};

/// The plan of one formula node.
struct NodePlan {
  NodeId id = 0;
  WindowAlgo window = WindowAlgo::kNone;
  bool covered = false;       // NaN-covered: plain min/max (see PlanNanFlag)
  bool needs_matrix = false;  // column evaluation: U/T with a matrix of left values
  // Covered through an atom checked at every step but the last: its value at the last step may
  // be NaN while the flag is clear (it never reaches the result; see PlanNanFlag).
  bool nan_at_last = false;
  // Bounds clamped to the trajectory's length at run time (a kernel with buffers in work
  // memory): the buffers hold min(bound, n) + 1 values, and the work per step is bounded by
  // min(bound, n) (docs/codegen.md, "Huge time bounds").
  bool clamped = false;
  std::int64_t width = 0;           // bounded: hi - lo + 1
  std::int64_t buffer_doubles = 0;  // sweep buffers, per trajectory, as the bounds give them
  Poly buffer_size;                 // the same, clamped to n when `clamped`
  StepCost cost;                    // this node's recurrence, per step of the sweep
  std::int64_t tape_per_step = 0;   // gradient tape operations per step (linear class)
};

/// The batch kernel's square roots, on whole vectors of lanes (see lower.cc).
struct SqrtSplit {
  bool used = false;
  std::vector<NodeId> roots;        // sqrt nodes, children first
  std::vector<bool> after;          // by scalar id: depends on a root (the second lane loop)
  std::vector<NodeId> carried;      // computed before the roots, used after them
  bool reads_state_before = false;  // the first lane loop reads the state row
  bool reads_state_after = false;   // the second one does
};

/// A sum or difference with a product operand, emitted as one `detail::mul_add(x, y, c)`
/// (x * y + c, with an FMA instruction where the target has one; lower.cc, PlanMulAdd).
struct MulAdd {
  NodeId x = 0, y = 0, c = 0;  // scalar ids
  bool neg_x = false;          // -x * y + c (a difference, or a negated product)
  bool neg_c = false;          // x * y - c
};

/// The smoothing bound |smooth - exact| <= (ln2 * c_ln2 + ln N * c_lnn + N ln2 * c_nln2 +
/// c_const) / beta (docs/gradients.md).
struct SoftBound {
  double ln2 = 0, lnn = 0, nln2 = 0, constant = 0;
  std::string Text() const;
};

/// The mirror image of a past-time operator: Y is X, O is F, H is G, S is U (and the others
/// are themselves). A forward pass runs a past operator's mirror in mirrored time.
FormulaOp MirrorOp(FormulaOp op);

/// The atoms and the scalar arithmetic one time loop computes, children first;
/// `scalar[id]`: scalar node `id` is emitted in this loop.
struct LoopInputs {
  std::vector<NodeId> atoms;
  std::vector<bool> scalar;
  bool reads_state = false;
};

/// One time loop of a kernel (docs/codegen.md, "Past-time operators"). The last is the
/// backward sweep, which computes the root's value; before it, alternately, a forward pass
/// (past-time operators, each run as its future mirror in mirrored time: step i of the loop is
/// row n - 1 - i) and a backward pass (future operators under past ones), each storing the
/// values later passes read in arrays of n values (`tK`, by row).
struct TimePass {
  bool forward = false;
  std::vector<bool> in;         // by node id: computed in this pass
  std::vector<NodeId> stored;   // its nodes a later pass reads (or the root), children first
  std::vector<NodeId> flagged;  // the flagged atoms (FormulaPlan::flagged_atoms) it checks
  LoopInputs inputs;            // what it computes
  bool needs_rem = false;       // it needs the steps after the current one (`rem`)
  /// The row of the loop's step `i`, as the kernels spell it.
  const char* Row() const { return forward ? "(n - 1 - i)" : "i"; }
};

struct FormulaPlan;

/// A sub-formula whose values at every row the column evaluation computes before its own
/// loops, or once per window end (docs/codegen.md, "Pre-evaluated sub-formulas"): an `S` whose
/// left operand reads before its window's start, in a formula that also has a `U`/`T` left
/// operand reading past its window's end. The pre-pass is the sub-formula's own kernels'
/// column evaluation (its time mirror's, over the reversed rows, with pre-passes of its own if
/// it needs them), a function of the header (emit_kernels.cc, PreFunction); it writes the
/// values into the array or column the main evaluation reads the node from
/// (KernelPlan::pre_evaluated), with the main evaluation's derivative codes.
struct PrePass {
  NodeId node = 0;
  std::shared_ptr<const FormulaDef> def;    // the sub-formula as a formula of its own
  std::shared_ptr<const FormulaPlan> plan;  // its kernels' plan (reversed)
  std::size_t array = 0;                    // the main evaluation's column array it fills
  // Once per window end e, on the rows [0, e] (KernelPlan::pre_per_column), else once.
  bool per_column = false;
};

/// The plan of one formula's kernels.
struct FormulaPlan {
  const FormulaDef* def = nullptr;
  KernelPlan kernel;  // reachability, class, atoms, scalars (straight-line)
  // The back end's view of the formula nodes, by id: each past-time operator as its future
  // mirror (MirrorOp), which a forward pass runs in mirrored time (docs/codegen.md,
  // "Past-time operators"). Every recurrence, buffer, cost and bound is planned on it.
  std::vector<FormulaNode> graph;
  // The time loops in the order they run; back() is the sweep. More than one only in the
  // linear class with past-time operators (a state formula is computed in every loop that
  // reads it; every other node in one).
  std::vector<TimePass> passes;
  std::vector<int> pass_of;           // by node id: the loop that computes it; -1: a state formula
  std::vector<NodeId> stored;         // every loop's stored nodes, in the order they run
  VectorLoops loops;                  // wide vector reductions, as loops (reduction.h)
  std::vector<NodePlan> nodes;        // by formula node id (only the reachable ones filled)
  std::vector<NodeId> flagged_atoms;  // atom indices checked into the NaN flag
  // Those of flagged_atoms checked only while i + 1 < n (every step but the last).
  std::vector<NodeId> flagged_but_last;
  bool rho_inf = true;  // rho_max is infinite
  bool linear = true;
  bool stack_buffers = true;        // linear, buffers small enough for the stack
  std::int64_t buffer_doubles = 0;  // all sweep buffers, per trajectory (unclamped)
  SqrtSplit split;                  // the batch kernel's square-root split
  // The single sweep (NAME, NAME_signal) computes its atoms this many steps at a time into
  // block buffers, then sweeps over the block; 0: one step at a time (lower.cc, PlanBlocks).
  int block_steps = 0;
  // The value kernels' (NAME, NAME_batch) square roots after the sweep (argument_sweep.h).
  ArgumentSweep args;
  // Without them, the single value kernel's top layer after the loop (top_layer.h).
  TopLayer top;
  std::map<NodeId, MulAdd> mul_add;  // by the sum's scalar id
  std::vector<bool> folded;          // by scalar id: a product only mul_adds use (not emitted)
  StepCost step;                     // one step of the sweep as emitted (the banner)
  Poly clamped_minmax;               // min/max per step of clamped bounded U scans (not in step)
  // The column evaluation's work memory: arrays of n doubles and matrices of n(n+1)/2.
  std::vector<NodeId> column_arrays, column_matrices;
  Poly work_doubles;  // `NAME(states, n, work)` needs this many doubles
  Poly tape_ops;      // the most min/max operations the generic evaluation performs
  Poly eval_doubles;  // work memory of `detail::NAME_eval` (values and codes)
  Poly grad_doubles;  // work memory of NAME_grad and NAME_smooth_grad (evaluation, tape, adjoints)
  // The largest n for which every work size above, in bytes, fits in 63 bits; past it the
  // work sizes saturate to SIZE_MAX and the kernels that take work memory return NaN.
  std::uint64_t max_n = 0;
  SoftBound bound;
  MonitorPlan monitor;  // the online monitor (monitor.h)
  // The kernels evaluate the formula's time mirror over the reversed rows (docs/codegen.md,
  // "Past-time operators"): an S left operand reads before its window's start, which the
  // mirror's column evaluation handles as a U left operand that reads past its window's end.
  // Then `mirror` is the spec with the mirrored formula graph, and the plan is the mirror's
  // (its kernel, graph, class and costs), except for the horizon and the monitor. (A pre-pass
  // planned in mirrored time that runs in the spec's own has the spec itself as `mirror`, not
  // owned: the plan lives no longer than the spec it was made from.)
  bool reversed = false;
  std::shared_ptr<const Model> mirror;
  // The pre-passes of the column evaluation, in the order they run (lower.h, PrePass); their
  // work memory starts after the main evaluation's own, `pre_work` (exact) and `pre_eval`
  // (generic) doubles in. `pre_reads_end`: a node pre-evaluated once has a future operator,
  // so its values are those of the whole window and the prefix kernel evaluates each prefix.
  std::vector<PrePass> pre;
  Poly pre_work, pre_eval;
  bool pre_reads_end = false;
  // The formula's horizon (horizon.h): every kernel but the signal evaluates it on
  // min(n, horizon + 1) rows, and the monitor holds its value after row `horizon`.
  std::int64_t horizon = kInfiniteHorizon;

  const NodePlan& node(NodeId id) const { return nodes[id]; }
  const TimePass& sweep() const { return passes.back(); }
  // Loops run before the sweep (past-time operators); then the root's value may be stored.
  bool has_forward() const { return passes.size() > 1; }
  bool needs_work() const { return !stack_buffers; }
  bool finite_horizon() const { return horizon != kInfiniteHorizon; }
};

/// Bounded F/G windows at least this wide use van Herk/Gil-Werman instead of a scan: the
/// window benchmark (docs/window-benchmark.md) measured the scan best for 2 values, a tie at
/// 4 and van Herk 3.4x faster at 8 (its cost per step does not grow with the width).
inline constexpr std::int64_t kVanHerkMinWidth = 5;

/// Steps per block of the single sweep's atoms (docs/codegen.md, "Atoms in blocks"): a
/// multiple of the 8 lanes of detail::sqrt_lanes.
inline constexpr int kBlockSteps = 16;
/// The most doubles of block buffers (two blocks each) a single sweep keeps on the stack; past
/// it, one step at a time.
inline constexpr std::int64_t kMaxBlockDoubles = 4096;

/// Most arithmetic statements one step of a kernel may have (docs/codegen.md, "Limits"): past
/// it a header would take the C++ compiler minutes, and `tltlc` reports an error instead.
inline constexpr std::size_t kMaxKernelStatements = 20000;

/// Empty when the kernels evaluate formula `root` (directly, or as its time mirror), else why
/// not (`tltlc check` and `emit` report it).
std::string UnsupportedPast(const Model& model, NodeId root);

/// The model whose formula graph the printers of `plan` read: `model`, or the time mirror.
inline const Model& PlannedModel(const Model& model, const FormulaPlan& plan) {
  return plan.reversed ? *plan.mirror : model;
}

/// The scalar nodes the statement of scalar node `id` reads: a wide reduction's dependences,
/// a mul_add's x, y and c, or the node's operands.
std::vector<NodeId> StatementOperands(const Model& model, const FormulaPlan& plan, NodeId id);

/// Plans the kernels of formula `def`. With `value_kernels`, the plan of the value kernels
/// (NAME and NAME_batch) only: they read the rows 0..min(n-1, H) of a formula of finite horizon
/// H and return the root's value at step 0, so an atom that value consumes at every one of
/// those rows is NaN-checked too (lower.cc, PlanNanFlag; docs/codegen.md, "The NaN flag").
FormulaPlan LowerFormula(const Model& model, const FormulaDef& def, bool value_kernels = false);
/// Whether the value kernels' plan of `plan`'s formula can differ from `plan`: a finite
/// horizon, no time loop before the sweep, no pre-pass, not a time mirror. Otherwise
/// LowerFormula with `value_kernels` gives the same plan.
bool HasOwnValuePlan(const FormulaPlan& plan);

/// The kernel class line's addition for the loops before the sweep: "" (none), ", after a
/// forward pass (past-time operators)", ", after 2 passes over the steps (...)", or the time
/// mirror's line.
std::string DescribePasses(const FormulaPlan& plan);

/// The banner's per-step cost line of a plan ("3 sqrt, 5 min/max, ...").
std::string CostLine(const FormulaPlan& plan);
/// The same for the value kernel when it takes square roots after the sweep (argument_sweep.h,
/// ArgumentSweep::step) or its top layer after the loop (top_layer.h, TopLayer::step), else "".
std::string ValueCostLine(const FormulaPlan& plan);
/// The banner's line on the kernels over time: the signal's and prefix kernels' cost, and
/// whether the monitor keeps constant memory (and if not, why not).
std::string OverTimeCostLine(const FormulaPlan& plan);

}  // namespace tltl
