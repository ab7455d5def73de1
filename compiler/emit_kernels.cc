// The kernel printers (emit_kernels.h). Every loop, buffer and min/max form they print was
// decided by the plan; the recurrences come from the one recurrence emitter.
#include "emit_kernels.h"

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <regex>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "codegen.h"
#include "derivative.h"
#include "recurrence.h"

namespace tltl {

namespace {

constexpr const char* kNaN = "std::numeric_limits<double>::quiet_NaN()";
constexpr int kLanes = LaneAlgebra::kLanes;

std::string L(Role role, NodeId id) { return LocalName(role, id); }

// A parameter, named only when the body uses it (unnamed parameters need no cast to void).
std::string Param(const std::string& type, const std::string& name, bool used) {
  return used ? type + " " + name : type;
}

class Printer {
 public:
  Printer(const FormulaKernels& k, CodeWriter& code)
      : model_(k.model), plan_(k.plan), names_(k.names), kn_(k.kn), code_(code) {
    NumberPrePasses(plan_);
  }

  // ---- atoms ----------------------------------------------------------------------------

  // The scalar arithmetic the atoms need, at state row `s` (with `only`, by scalar id, just the
  // statements it marks); square roots from lane_sqrt in the batch kernel without a split,
  // scalar_sqrt elsewhere (both the same bits as std::sqrt).
  void Arithmetic(bool lane_sqrt, const std::vector<bool>* only = nullptr) const {
    for (NodeId id : plan_.kernel.scalars) {
      const ScalarNode& n = model_.arith.node(id);
      if (n.op == ScalarOp::kState || plan_.folded[id]) continue;
      if (only != nullptr && !(*only)[id]) continue;
      Statement(id, lane_sqrt);
    }
  }

  // The same for one time loop: only the statements its atoms need.
  void Arithmetic(const LoopInputs& in) const { Arithmetic(false, &in.scalar); }

  // `const double aK = ...;`, or a wide reduction's loops (reduction.h).
  void Statement(NodeId id, bool lane_sqrt) const {
    const auto r = plan_.loops.by_root.find(id);
    if (r != plan_.loops.by_root.end()) {
      for (const std::string& line : ReductionForward(model_.arith, r->second)) code_.Line(line);
      return;
    }
    code_.Linef("const double {} = {};", L(Role::kArith, id), Expr(id, lane_sqrt));
  }

  std::string Expr(NodeId id, bool lane_sqrt) const {
    const ScalarNode& n = model_.arith.node(id);
    if (lane_sqrt && n.op == ScalarOp::kSqrt) {
      return "detail::lane_sqrt(" + ScalarOperandCpp(model_.arith, n.a) + ")";
    }
    if (auto f = plan_.mul_add.find(id); f != plan_.mul_add.end()) {  // x * y + c (lower.cc)
      const MulAdd& m = f->second;
      return fmt::format("detail::mul_add({}{}, {}, {}{})", m.neg_x ? "-" : "",
                         ScalarOperandCpp(model_.arith, m.x), ScalarOperandCpp(model_.arith, m.y),
                         m.neg_c ? "-" : "", ScalarOperandCpp(model_.arith, m.c));
    }
    return ScalarExprCpp(model_.arith, id);
  }

  // `const double pJ = margin * (1 / scale);` per atom (of `atoms`, default all).
  void AtomScaling(const std::vector<NodeId>* atoms = nullptr) const {
    for (NodeId j : atoms != nullptr ? *atoms : plan_.kernel.atoms) {
      const Atom& atom = model_.atoms[j];
      const std::string margin = ScalarOperandCpp(model_.arith, atom.margin);
      if (atom.scale == 1) {
        code_.Linef("const double {} = {};", L(Role::kAtom, j), margin);
      } else {
        code_.Linef("const double {} = {} * {};  // / {}", L(Role::kAtom, j), margin,
                    CppDouble(1 / atom.scale), CppDouble(atom.scale));
      }
    }
  }

  // The generic evaluation's leaves: value and code (1 + step * atoms + slot), for the
  // atoms of `in` at row `row`; a pre-pass's (lower.h, PrePass) as the formula numbers them
  // (`codes_`), at the trajectory's rows (`row0` on).
  void Leaves(const LoopInputs& in, const std::string& row) const {
    const std::vector<NodeId>& numbering = (codes_ != nullptr ? *codes_ : plan_.kernel).atoms;
    const std::size_t k = numbering.size();
    const std::string code_row = pre_fn_ ? "(row0 + " + row + ")" : row;
    for (std::size_t slot = 0; slot < k; ++slot) {
      const NodeId j = numbering[slot];
      if (std::find(in.atoms.begin(), in.atoms.end(), j) == in.atoms.end()) continue;
      code_.Linef("const gv {} = cx.leaf({}, static_cast<double>({} * {} + {}));",
                  L(Role::kLeaf, j), L(Role::kAtom, j), code_row, k, slot + 1);
    }
  }

  void RowPointer(bool reads = true, const std::string& row = "i") const {
    if (plan_.kernel.reads_state && reads) {
      code_.Linef("const double* const s = states + {} * state_dim;", row);
    }
  }

  // ---- the exact kernel -----------------------------------------------------------------

  void Exact() const {
    const std::string& name = kn_.value;
    const bool work = plan_.needs_work();
    code_.Linef(
        "/// rho({}, 0, n-1) of the trajectory `states` (n rows of state_dim, row-major){}", name,
        work ? fmt::format(",\n/// with caller work memory of {}(n) doubles;", kn_.work_size)
             : ";");
    code_.Line("/// NaN when n == 0 or when a state the formula reads is NaN.");
    if (plan_.args.used) {
      std::string atoms;
      int count = 0;
      for (NodeId j : plan_.kernel.atoms) {
        if (!plan_.args.arg_only[j]) continue;
        atoms += (atoms.empty() ? "" : ", ") + L(Role::kAtom, j);
        ++count;
      }
      code_.Linef("/// Sweeps {} on {} and takes {} after the loop", atoms,
                  count == 1 ? "its square root's argument" : "their square roots' arguments",
                  count == 1 ? "the root" : "the roots");
      code_.Line("/// (docs/codegen.md, \"Square roots after the sweep\").");
    }
    if (plan_.finite_horizon()) {
      code_.Linef("/// Reads only the rows 0..min(n-1, {}) (the formula's horizon).",
                  plan_.horizon);
    }
    std::vector<std::string> params = {Param("const double*", "states", plan_.kernel.reads_state),
                                       "std::size_t n"};
    if (work) params.push_back("double* work");
    code_.OpenCall("inline double " + name, params, " noexcept {");
    code_.Linef("if ({}) return {};", plan_.work_doubles.IsConstant() ? "n == 0" : TooLong(), kNaN);
    ClampToHorizon();
    const ExactAlgebra algebra;
    Body(algebra, /*leaves=*/false);
    code_.Close();
  }

  // The body of a single-trajectory kernel with `algebra` (exact or generic): the backward
  // sweep, or the column evaluation; `leaves`: the atoms also as the generic values `lJ`.
  // `output`: return the value, or write the signal or the prefix robustness to `out`.
  void Body(const Algebra& algebra, bool leaves, ColumnOutput output = ColumnOutput::kValue) const {
    RecurrenceEmitter rec(model_, plan_, algebra, code_);
    // The atoms of one time loop at row `row`.
    auto loop_atoms = [&](const LoopInputs& in, const std::string& row, bool rem) {
      RowPointer(in.reads_state, row);
      if (rem) {
        code_.Line("const std::size_t rem = n - 1 - i;  // steps after this one");
      }
      Arithmetic(in);
      AtomScaling(&in.atoms);
      if (leaves) Leaves(in, row);
    };
    // (A time mirror reads the rows from the last, lower.h, FormulaPlan::reversed; so does a
    // pre-pass whose caller's rows are reversed, `flip_`.)
    auto atoms = [&] {
      loop_atoms(plan_.sweep().inputs, plan_.reversed != flip_ ? "(n - 1 - i)" : "i",
                 plan_.linear && plan_.sweep().needs_rem);
    };
    if (!plan_.linear) {
      const bool generic = algebra.Type() == "gv";
      PrePasses(generic);
      rec.Columns(atoms, output, [&](NodeId id) { PreColumn(id, generic); });
      return;
    }
    // The linear sweep runs backward, so its value at step i is the suffix's: the signal.
    const bool signal = output == ColumnOutput::kSignal;
    // The exact kernels take their atoms from block buffers (lower.cc, PlanBlocks). The value
    // kernel may take some square roots after the sweep (argument_sweep.h); when it takes
    // them all there, it computes its atoms one step at a time (the blocks are for the roots).
    const bool blockable = plan_.block_steps > 0 && !leaves;
    const ArgumentSweep* args = blockable && output == ColumnOutput::kValue && algebra.Exact() &&
                                        !algebra.Lanes() && plan_.args.used && !pre_fn_
                                    ? &plan_.args
                                    : nullptr;
    const bool blocks = blockable && (args == nullptr || !args->roots.empty());
    // Without them, the value kernel's top layer comes after the loop (top_layer.h).
    const TopLayer* top = args == nullptr && output == ColumnOutput::kValue && algebra.Exact() &&
                                  !algebra.Lanes() && plan_.top.used() && !pre_fn_
                              ? &plan_.top
                              : nullptr;
    rec.SweepArguments(args);
    if (top != nullptr) rec.SkipTopLayer(*top);
    rec.SweepState();
    if (args != nullptr) ArgumentState(*args, algebra);
    if (top != nullptr) KeptState(top->kept, algebra);
    if (!signal) code_.Linef("{} result = {};", algebra.Type(), algebra.Const("0.0"));
    if (!plan_.flagged_atoms.empty()) {
      code_.Line("double nan_seen = 0;  // 1 after a NaN in an atom consumed at every step");
    }
    for (std::size_t k = 0; k + 1 < plan_.passes.size(); ++k) {
      // The loops before the sweep (past-time operators): a forward one runs their future
      // mirrors in mirrored time.
      const TimePass& pass = plan_.passes[k];
      RecurrenceEmitter loop(model_, plan_, algebra, code_, k);
      code_.Open(pass.forward
                     ? "for (std::size_t i = n; i-- > 0;) {  // a forward pass: row n - 1 - i"
                     : "for (std::size_t i = n; i-- > 0;) {  // a backward pass");
      loop_atoms(pass.inputs, pass.Row(), pass.needs_rem);
      loop.NanFlagUpdate();
      loop.Step();
      loop.Store();
      loop.BlockEnds();
      code_.Close();
    }
    if (blocks) {
      // One loop over the steps, as without blocks; when it reaches a step before the current
      // block, the block computed ahead becomes the current one and the next block's atoms are
      // computed ahead, into the other half of the buffers (a condition on the time index
      // only). So the sweep's state stays in registers, the step's code is not unrolled apart
      // from the blocks, and the next block's square roots overlap the sweep over this one.
      // The first block is computed before the loop (its code twice: a `while` that did both
      // in the loop made g++'s task 2 13 % slower).
      const int b = plan_.block_steps;
      // The block of the steps [first, end): its prefetch and atoms, in a scope of its own.
      auto block = [&](const std::string& opening, const std::string& end) {
        code_.Open(opening);
        code_.Linef("const std::size_t first = ahead, end = {};", end);
        BlockPrefetch();
        BlockAtoms(args);
        code_.Close();
      };
      BlockBuffers(args);
      code_.Line("std::size_t start = n;  // the current block's first step (none yet)");
      code_.Linef(
          "std::size_t ahead = n > {0}u ? n - {0}u : 0;  // the block ahead: [ahead, start)", b);
      code_.Linef("std::size_t half = 0;   // the buffers' half it goes to: 0 or {}", b);
      code_.Line("std::size_t off = 0;    // step i of the current block is at i + off (mod 2^64)");
      block("{  // the first block: the last steps", "n");
      code_.Linef("half = {}u;", b);
      code_.Open("for (std::size_t i = n; i-- > 0;) {");
      code_.Open(
          "if (i < start) {  // the block ahead becomes the current one; the next goes ahead");
      code_.Linef("off = ({}u - half) - ahead;  // the half written last", b);
      code_.Line("start = ahead;");
      code_.Linef("ahead = start > {0}u ? start - {0}u : 0;", b);
      block("if (ahead < start) {  // the steps [first, end)", "start");
      code_.Linef("half = {}u - half;", b);
      code_.Close();
      if (plan_.sweep().needs_rem) {
        code_.Line("const std::size_t rem = n - 1 - i;  // steps after this one");
      }
      for (NodeId j : args != nullptr ? args->atoms : plan_.kernel.atoms) {
        code_.Linef("const double {} = {}[i + off];", L(Role::kAtom, j), L(Role::kBlockAtom, j));
      }
      if (args != nullptr) {
        ArgumentReads(*args, [&](NodeId root) { return L(Role::kBlockArith, root) + "[i + off]"; });
      }
    } else if (args != nullptr) {
      code_.Open("for (std::size_t i = n; i-- > 0;) {");
      ArgumentAtoms(*args);
    } else {
      code_.Open("for (std::size_t i = n; i-- > 0;) {");
      atoms();
    }
    rec.NanFlagUpdate();
    rec.Step();
    if (args != nullptr) {
      ArgumentStep(*args, rec, algebra);  // the root's value comes after the loop
    } else if (top != nullptr) {
      KeptStores(top->kept, rec, algebra);  // so does the root's value
    } else if (signal && plan_.flagged_atoms.empty()) {
      code_.Linef("out[i] = {};", algebra.Result(rec.RootValue()));
    } else if (signal) {
      code_.Linef("out[i] = {};",
                  algebra.Result(fmt::format("(nan_seen != 0 ? {} : {})", algebra.Const(kNaN),
                                             rec.RootValue())));
    } else {
      code_.Linef("result = {};", rec.RootValue());
    }
    rec.BlockEnds();
    code_.Close();
    if (signal) return;
    if (args != nullptr) ArgumentsAfter(*args, rec, algebra);
    if (top != nullptr) TopLayerAfter(*top, rec, algebra);
    if (plan_.flagged_atoms.empty()) {
      code_.Linef("return {};", algebra.Result("result"));
    } else {
      code_.Linef("return nan_seen != 0 ? {} : {};", algebra.Const(kNaN), algebra.Result("result"));
    }
  }

  // ---- pre-passes (docs/codegen.md, "Pre-evaluated sub-formulas") -------------------------

  // A pre-pass's function: `detail::NAME_preK` (exact) or `NAME_preK_gv` (generic), K its
  // number in the formula's pre-passes, depth-first.
  std::string PreName(const PrePass& pre, bool generic) const {
    return fmt::format("{}_pre{}{}", kn_.value, pre_index_->at(&pre), generic ? "_gv" : "");
  }

  // Numbers this printer's pre-passes and theirs, depth-first (the top printer's map).
  void NumberPrePasses(const FormulaPlan& plan) const {
    for (const PrePass& pre : plan.pre) {
      NumberPrePasses(*pre.plan);
      const int k = static_cast<int>(pre_index_->size());
      pre_index_->emplace(&pre, k);
    }
  }

  // The printer of a pre-pass's function (`sub`: its plan). Its rows are its caller's in the
  // caller's planned time: read from the last when the caller's are and the caller is not a
  // time mirror, or the other way round (`flip_`).
  Printer Sub(const FormulaKernels& sub) const {
    Printer printer(sub, code_);
    printer.codes_ = codes_ != nullptr ? codes_ : &plan_.kernel;
    printer.flip_ = flip_ != plan_.reversed;
    printer.pre_fn_ = true;
    printer.pre_index_ = pre_index_;
    return printer;
  }

  // The functions of the pre-passes, nested ones first, in namespace detail (exact or generic).
  void PreFunctions(bool generic) const {
    for (const PrePass& pre : plan_.pre) {
      const FormulaKernels sub{PlannedModel(model_, *pre.plan), *pre.plan, names_, kn_};
      const Printer printer = Sub(sub);
      printer.PreFunctions(generic);
      printer.PreFunction(pre, PreName(pre, generic), generic);
      code_.Line("");
    }
  }

  // Pre-pass `pre`'s function, printed by its own printer: its formula node's value at every
  // row of the n rows `states` into `pre_out`, by its own column evaluation; `row0` is the
  // input's first row in the trajectory (the derivative codes' rows).
  void PreFunction(const PrePass& pre, const std::string& name, bool generic) const {
    code_.Linef(
        "/// Pre-pass {} of `{}` (docs/codegen.md, \"Pre-evaluated sub-formulas\"): the value of",
        pre_index_->at(&pre), kn_.value);
    code_.Linef("/// formula node {} at every row of the n rows `states`{}, into pre_out.",
                pre.node, flip_ ? " (read from the last)" : "");
    const bool reads = plan_.kernel.reads_state;
    if (generic) {
      code_.Line("template <class C>");
      code_.OpenCall("inline void " + name,
                     {Param("const double*", "states", reads), "std::size_t n",
                      Param("std::size_t", "row0", !plan_.kernel.atoms.empty()), "C& cx",
                      "double* work", "const gbuf pre_out"},
                     " noexcept {");
      Body(GenericAlgebra(), /*leaves=*/true, ColumnOutput::kRows);
    } else {
      code_.OpenCall("inline void " + name,
                     {Param("const double*", "states", reads), "std::size_t n", "double* work",
                      "double* const pre_out"},
                     " noexcept {");
      Body(ExactAlgebra(), /*leaves=*/false, ColumnOutput::kRows);
    }
    code_.Close();
  }

  // The calls of the pre-passes that run once, before the column evaluation binds its work
  // memory: each writes into the array the main evaluation reads its node from, with its work
  // memory after the main evaluation's.
  void PrePasses(bool generic) const {
    for (const PrePass& pre : plan_.pre) {
      if (!pre.per_column) PreCall(pre, generic, "states", "n", pre_fn_ ? "row0" : "0", pre.array);
    }
  }

  // The call of pre-pass `pre` on `rows` rows from `states`, into column array `array` (or, with
  // `column`, into that column).
  void PreCall(const PrePass& pre, bool generic, const std::string& states, const std::string& rows,
               const std::string& row0, std::size_t array, const std::string& column = "") const {
    const std::string in = plan_.kernel.reads_state ? states : "nullptr";
    const std::string work =
        fmt::format("work + {}", (generic ? plan_.pre_eval : plan_.pre_work).Cpp());
    if (generic) {
      const std::string out = !column.empty() ? column
                                              : fmt::format("gbuf{{work + {} * n, work + {} * n}}",
                                                            2 * array, 2 * array + 1);
      code_.Linef("detail::{}({}, {}, {}, cx, {}, {});", PreName(pre, true), in, rows,
                  pre.plan->kernel.atoms.empty() ? "0" : row0, work, out);
    } else {
      const std::string out = !column.empty() ? column : fmt::format("work + {} * n", array);
      code_.Linef("detail::{}({}, {}, {}, {});", PreName(pre, false), in, rows, work, out);
    }
  }

  // The call of a pre-pass that runs once per window end e, on the rows [0, e] of this
  // evaluation's time: the input's first e + 1 rows, or its last when they are read from the
  // last.
  void PreColumn(NodeId id, bool generic) const {
    for (const PrePass& pre : plan_.pre) {
      if (pre.node != id) continue;
      const bool last = flip_ != plan_.reversed;
      const std::string states = last ? "states + (n - 1 - e) * state_dim" : "states";
      std::string row0 = last ? "n - 1 - e" : "0";
      if (pre_fn_) row0 = last ? "row0 + (n - 1 - e)" : "row0";
      PreCall(pre, generic, states, "e + 1", row0, 0, LocalName(Role::kColumn, id));
    }
  }

  // ---- atoms in blocks (docs/codegen.md, "Atoms in blocks") -------------------------------

  // The block buffers: each atom's values at the steps [start, end) of the block, each root's
  // argument (then its value) and each value carried past the roots. The roots' buffers start
  // zeroed: sqrt_lanes reads all of them, also past a short block's end. With `args`
  // (argument_sweep.h) only the atoms and carried values the sweep still needs; the roots of
  // the arguments-only atoms keep their arguments.
  void BlockBuffers(const ArgumentSweep* args = nullptr) const {
    const int b = 2 * plan_.block_steps;  // two blocks: the current one and the one ahead
    code_.Linef("// The atoms are computed {} steps at a time into these block buffers, in loops",
                plan_.block_steps);
    code_.Line("// without a dependence between steps (so they vectorize), then swept over; each");
    code_.Line("// buffer holds the current block and the one computed ahead.");
    for (NodeId id : plan_.split.carried) {
      if (args == nullptr || args->needed[id]) {
        code_.Linef("double {}[{}];", L(Role::kBlockArith, id), b);
      }
    }
    for (NodeId id : plan_.split.roots) {
      code_.Linef("double {}[{}] = {{}};", L(Role::kBlockArith, id), b);
    }
    for (NodeId j : args != nullptr ? args->atoms : plan_.kernel.atoms) {
      code_.Linef("double {}[{}];", L(Role::kBlockAtom, j), b);
    }
  }

  // Each block reads its rows forward (so that its loops vectorize) while the blocks go
  // backward, which the hardware prefetchers do not follow: the rows two blocks ahead are
  // prefetched, one cache line (8 doubles) at a time (GCC and clang; a hint, never a fault).
  void BlockPrefetch() const {
    if (!plan_.kernel.reads_state) return;
    const int b = plan_.block_steps;
    code_.Line("#if defined(__GNUC__)");
    code_.Open(fmt::format("if (first >= {}u) {{  // the rows two blocks ahead", 2 * b));
    code_.Open(fmt::format("for (std::size_t j = 0; j < {} * state_dim; j += 8) {{", b));
    code_.Linef("__builtin_prefetch(states + (first - {}u) * state_dim + j);", 2 * b);
    code_.Close();
    code_.Close();
    code_.Line("#endif");
  }

  // The block's atoms: the steps first + j for j in [0, end - first), at half + j of the
  // buffers, with the batch kernel's square-root split over steps instead of lanes: the
  // arithmetic before the roots, the roots on whole blocks (detail::sqrt_lanes, 8 steps per
  // call), the rest and the atoms. With `args` (argument_sweep.h), only what the sweep still
  // needs: no root of an arguments-only atom, nor the arithmetic after it.
  void BlockAtoms(const ArgumentSweep* args = nullptr) const {
    const SqrtSplit& split = plan_.split;
    auto needed = [&](NodeId id) { return args == nullptr || args->needed[id]; };
    const std::string loop = "for (std::size_t j = 0; j < end - first; ++j) {";
    const std::string row = "const double* const s = states + (first + j) * state_dim;";
    code_.Open(loop);
    if (args != nullptr ? args->reads_state_before : split.reads_state_before) code_.Line(row);
    for (NodeId id : plan_.kernel.scalars) {
      if (split.after[id] || model_.arith.node(id).op == ScalarOp::kState) continue;
      if (plan_.folded[id] || !needed(id)) continue;
      Statement(id, false);
    }
    for (NodeId id : split.carried) {
      if (!needed(id)) continue;
      code_.Linef("{}[half + j] = {};", L(Role::kBlockArith, id), L(Role::kArith, id));
    }
    for (NodeId id : split.roots) {
      code_.Linef("{}[half + j] = {};  // the argument", L(Role::kBlockArith, id),
                  RootArgument(id));
    }
    code_.Close();
    for (NodeId id : args != nullptr ? args->roots : split.roots) {
      for (int k = 0; k < plan_.block_steps; k += kLanes) {
        code_.Linef("detail::sqrt_lanes({} + half{});", L(Role::kBlockArith, id),
                    k == 0 ? std::string() : fmt::format(" + {}", k));
      }
    }
    const std::vector<NodeId>& atoms = args != nullptr ? args->atoms : plan_.kernel.atoms;
    if (args != nullptr && atoms.empty()) return;
    code_.Open(loop);
    if (args != nullptr ? args->reads_state_after : split.reads_state_after) code_.Line(row);
    for (NodeId id : split.carried) {
      if (!needed(id)) continue;
      code_.Linef("const double {} = {}[half + j];", L(Role::kArith, id), L(Role::kBlockArith, id));
    }
    for (NodeId id : plan_.kernel.scalars) {
      if (!split.after[id] || plan_.folded[id] || !needed(id)) continue;
      if (model_.arith.node(id).op == ScalarOp::kSqrt) {
        code_.Linef("const double {} = {}[half + j];", L(Role::kArith, id),
                    L(Role::kBlockArith, id));
      } else {
        Statement(id, false);
      }
    }
    AtomScaling(&atoms);
    for (NodeId j : atoms) {
      code_.Linef("{}[half + j] = {};", L(Role::kBlockAtom, j), L(Role::kAtom, j));
    }
    code_.Close();
  }

  // ---- square roots after the sweep (argument_sweep.h) ----------------------------------

  // The running min/max on arguments (from the identity), and the kept top-layer values.
  void ArgumentState(const ArgumentSweep& args, const Algebra& al) const {
    auto identity = [](bool max) { return max ? "-detail::inf" : "detail::inf"; };
    code_.Line("// On square roots' arguments: F/G and channels (argument_sweep.h); kept values.");
    for (NodeId id : args.arg_nodes) {
      if (plan_.graph[id].op != FormulaOp::kEventually &&
          plan_.graph[id].op != FormulaOp::kAlways) {
        continue;
      }
      al.DeclareState(code_, L(Role::kArgAccum, id), identity(args.arg_max[id]));
    }
    for (std::size_t c = 0; c < args.channels.size(); ++c) {
      al.DeclareState(code_, L(Role::kChannel, static_cast<NodeId>(c)),
                      identity(args.channels[c].max));
    }
    KeptState(args.kept, al);
  }

  // The kept top-layer operands' states (their values at the latest step).
  void KeptState(const std::vector<NodeId>& kept, const Algebra& al) const {
    for (NodeId id : kept) al.DeclareState(code_, L(Role::kKept, id), "0.0");
  }

  // Their updates at the end of a step.
  void KeptStores(const std::vector<NodeId>& kept, const RecurrenceEmitter& rec,
                  const Algebra& al) const {
    for (NodeId id : kept) code_.Linef("{} = {};", al.State(L(Role::kKept, id)), rec.Value(id));
  }

  // One step's atoms when every root is taken after the sweep: the statements they and the
  // arguments need, the arguments, and the other atoms.
  void ArgumentAtoms(const ArgumentSweep& args) const {
    const bool reads = args.reads_state_before || args.reads_state_after;
    RowPointer(reads);
    // Rows of a cache line or more, read backward: the row 32 steps ahead is prefetched (a
    // hint, never a fault; task 1 at N = 50000 4.8 -> 3.3 ns per step, docs/benchmarks.md).
    if (reads && plan_.kernel.reads_state && model_.state_dim >= 8) {
      code_.Line("#if defined(__GNUC__)");
      code_.Line("__builtin_prefetch(states + (i >= 32u ? i - 32u : 0) * state_dim);");
      code_.Line("#endif");
    }
    if (plan_.sweep().needs_rem) {
      code_.Line("const std::size_t rem = n - 1 - i;  // steps after this one");
    }
    Arithmetic(false, &args.needed);
    ArgumentReads(args, [&](NodeId root) { return RootArgument(root); });
    AtomScaling(&args.atoms);
  }

  // `const double qJ = ...;` for each arguments-only atom J: its root's argument, `source(root)`.
  void ArgumentReads(const ArgumentSweep& args,
                     const std::function<std::string(NodeId)>& source) const {
    for (NodeId j : plan_.kernel.atoms) {
      if (!args.arg_only[j]) continue;
      code_.Linef("const double {} = {};  // the square root's argument", L(Role::kArgument, j),
                  source(args.root_of[j]));
    }
  }

  // The operand of square root `root` (its argument, as the statements spell it).
  std::string RootArgument(NodeId root) const {
    return ScalarOperandCpp(model_.arith, model_.arith.node(root).a);
  }

  // A node's value on arguments at the current step.
  std::string ArgumentValue(NodeId id, const Algebra& al) const {
    const FormulaNode& n = plan_.graph[id];
    if (n.op == FormulaOp::kAtom) return L(Role::kArgument, n.a);
    if (n.op == FormulaOp::kEventually || n.op == FormulaOp::kAlways) {
      return al.State(L(Role::kArgAccum, id));
    }
    return L(Role::kArgValue, id);
  }

  // One step on arguments (after the sweep's own): the nodes, the channels, the kept values.
  void ArgumentStep(const ArgumentSweep& args, const RecurrenceEmitter& rec,
                    const Algebra& al) const {
    auto op = [&](bool max, const std::string& a, const std::string& b, NodeId id) {
      const bool fast = plan_.node(id).covered;
      return max ? al.Max(a, b, fast) : al.Min(a, b, fast);
    };
    for (NodeId id : args.arg_nodes) {
      const FormulaNode& n = plan_.graph[id];
      if (n.op == FormulaOp::kAtom) continue;
      const bool max = args.arg_max[id];
      if (n.op == FormulaOp::kEventually || n.op == FormulaOp::kAlways) {
        const std::string g = al.State(L(Role::kArgAccum, id));
        code_.Linef("{} = {};", g, op(max, ArgumentValue(n.a, al), g, id));
      } else {
        code_.Linef("const double {} = {};", L(Role::kArgValue, id),
                    op(max, ArgumentValue(n.a, al), ArgumentValue(n.b, al), id));
      }
    }
    for (std::size_t c = 0; c < args.channels.size(); ++c) {
      const ArgumentSweep::Channel& ch = args.channels[c];
      std::string acc = al.State(L(Role::kChannel, static_cast<NodeId>(c)));
      const std::string var = acc;
      for (auto it = ch.leaves.rbegin(); it != ch.leaves.rend(); ++it) {
        acc = op(ch.max, ArgumentValue(*it, al), acc, ch.node);
      }
      code_.Linef("{} = {};", var, acc);
    }
    KeptStores(args.kept, rec, al);
  }

  // Atom j's robustness from a value `x` of its square root's argument: its margin's chain
  // down to the root (argument_sweep.cc, ChainOf), spelled as the atom's statements are, and
  // its scaling.
  std::string AtomOfArgument(NodeId j, NodeId root, const std::string& x) const {
    const ScalarGraph& g = model_.arith;
    // The chain's nodes and their non-constant operands, from the margin down (no recursion: a
    // chain may be long).
    std::vector<std::pair<NodeId, NodeId>> chain;
    const Atom& atom = model_.atoms[j];
    for (NodeId id = atom.margin; id != root;) {
      const ScalarNode& n = g.node(id);
      const NodeId operand = Arity(n.op) > 1 && g.IsConst(n.a) ? n.b : n.a;
      chain.emplace_back(id, operand);
      id = operand;
    }
    ScalarNaming naming;
    naming.value = "@";
    std::string text = fmt::format("detail::scalar_sqrt({})", x);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      std::string outer = ScalarExprCpp(g, it->first, naming);
      const std::string name = fmt::format("@{}", it->second);
      outer.replace(outer.find(name), name.size(), it->second == root ? text : "(" + text + ")");
      text = std::move(outer);
    }
    if (atom.scale == 1) return text;
    return fmt::format("({}) * {}", text, CppDouble(1 / atom.scale));
  }

  // After the loop: the hoisted nodes from their channels, the top layer's && and ||, and the
  // root's value as `result`.
  // (In the batch kernel inside a loop over the lanes, `al` the lanes' algebra; the root's
  // value then goes to `result[l]`, with the kernels' + 0.0.)
  void ArgumentsAfter(const ArgumentSweep& args, const RecurrenceEmitter& rec,
                      const Algebra& al) const {
    const auto value = AfterValue(args.skipped, args.kept, rec, al);
    code_.Line("// The square roots of the hoisted nodes' extreme arguments, and the top layer.");
    for (NodeId v : args.hoisted) {
      const bool max = plan_.graph[v].op == FormulaOp::kEventually;
      const bool fast = plan_.node(v).covered;
      std::string acc;
      for (std::size_t c = args.channels.size(); c-- > 0;) {
        const ArgumentSweep::Channel& ch = args.channels[c];
        if (ch.node != v) continue;
        const std::string h = AtomOfArgument(ch.atom, args.root_of[ch.atom],
                                             al.State(L(Role::kChannel, static_cast<NodeId>(c))));
        acc = acc.empty() ? h : (max ? al.Max(h, acc, fast) : al.Min(h, acc, fast));
      }
      code_.Linef("const double {} = {};", L(Role::kFinal, v), acc);
    }
    AfterNodes(args.after, value, al);
  }

  // The single value kernel's top layer after the loop (top_layer.h): its && and || from the
  // kept operands and the states that hold the others' values at step 0, and the root's value
  // as `result`.
  void TopLayerAfter(const TopLayer& top, const RecurrenceEmitter& rec, const Algebra& al) const {
    code_.Line("// The top layer, from the values at step 0 (top_layer.h).");
    AfterNodes(top.after, AfterValue(top.skipped, top.kept, rec, al), al);
  }

  // A top-layer operand's value after the loop: a `skipped` node's (one after the loop), its
  // `kept` state, or the sweep state that holds its value at step 0 (ValueIsState).
  std::function<std::string(NodeId)> AfterValue(const std::vector<bool>& skipped,
                                                const std::vector<NodeId>& kept,
                                                const RecurrenceEmitter& rec,
                                                const Algebra& al) const {
    return [this, &skipped, &kept, &rec, &al](NodeId id) {
      if (skipped[id]) return L(Role::kFinal, id);
      const bool own = std::find(kept.begin(), kept.end(), id) != kept.end();
      return own ? al.State(L(Role::kKept, id)) : rec.Value(id);
    };
  }

  // The top layer's `after` nodes, children first, from their operands' `value`s, and the
  // root's value as `result` (or `result[l]` in lanes).
  void AfterNodes(const std::vector<NodeId>& after, const std::function<std::string(NodeId)>& value,
                  const Algebra& al) const {
    for (NodeId id : after) {
      const FormulaNode& n = plan_.graph[id];
      const bool fast = plan_.node(id).covered;
      const std::string a = value(n.a), b = value(n.b);
      code_.Linef("const double {} = {};", L(Role::kFinal, id),
                  n.op == FormulaOp::kOr ? al.Max(a, b, fast) : al.Min(a, b, fast));
    }
    if (al.Lanes()) {
      code_.Linef("result[l] = {};", al.Result(value(plan_.kernel.root)));
    } else {
      code_.Linef("result = {};", value(plan_.kernel.root));
    }
  }

  // A formula of finite horizon H reads only the rows 0..min(n-1, H) (horizon.h), so its
  // kernels evaluate it on min(n, H + 1) rows: `n = n < H + 1 ? n : H + 1;`. Nothing for an
  // infinite horizon.
  void ClampToHorizon() const {
    if (!plan_.finite_horizon()) return;
    code_.Linef("n = n < {0}u ? n : {0}u;  // horizon {1}: rows past {1} are not read",
                plan_.horizon + 1, plan_.horizon);
  }

  // `n`, or `(n < H + 1 ? n : H + 1)` for a finite horizon H: the rows a kernel evaluates (for
  // sizing its work memory).
  std::string Rows() const {
    if (!plan_.finite_horizon()) return "n";
    return fmt::format("(n < {0}u ? n : {0}u)", plan_.horizon + 1);
  }

  // `n == 0 || n > max_n`: no steps, or so many that the work sizes saturate.
  std::string TooLong() const { return fmt::format("n == 0 || n > {}u", plan_.max_n); }

  // `return size;`, saturated to SIZE_MAX past max_n (docs/codegen.md, "Limits").
  std::string SizeReturn(const Poly& size) const {
    if (size.IsConstant()) return fmt::format("return {};", size.Cpp());
    return fmt::format("return n > {}u ? ~std::size_t{{0}} : {};", plan_.max_n, size.Cpp());
  }

  void WorkSize() const {
    const bool constant = plan_.work_doubles.IsConstant();
    code_.Linef("/// Work memory (in doubles) `{}(states, n, work)` needs for n steps{}.",
                kn_.value, plan_.needs_work() ? "" : ": none");
    if (!constant) {
      code_.Linef("/// SIZE_MAX past n = {} (the kernel then returns NaN).", plan_.max_n);
    }
    code_.Linef("inline constexpr std::size_t {}({}) noexcept {{ {} }}", kn_.work_size,
                constant ? "std::size_t" : "std::size_t n", SizeReturn(plan_.work_doubles));
  }

  void ExactKernels() const {
    const std::string& name = kn_.value;
    if (!plan_.needs_work()) {
      Exact();
      code_.Line("");
      WorkSize();
      code_.Line("");
      code_.Linef("/// The same as `{}(states, n)`; `work` is not used.", name);
      code_.Open(
          fmt::format("inline double {}(const double* states, std::size_t n, double*) "
                      "noexcept {{",
                      name));
      code_.Linef("return {}(states, n);", names_.Qualified(name));
      code_.Close();
      code_.Line("");
      Lanes();
      code_.Line("");
      Batch();
      return;
    }
    if (!plan_.pre.empty()) {
      code_.Line("namespace detail {");
      PreFunctions(/*generic=*/false);
      code_.Line("}  // namespace detail");
      code_.Line("");
    }
    WorkSize();
    code_.Line("");
    Exact();
    code_.Line("");
    AllocatingWrappers();
  }

  // ---- the kernels over time --------------------------------------------------------------

  // NAME_monitor, NAME_signal, NAME_prefix and their batch forms.
  void OverTime() const {
    code_.Line("");
    Monitor();
    code_.Line("");
    Signal();
    code_.Line("");
    Prefix();
    code_.Line("");
    OverTimeBatch(kn_.signal_batch, kn_.signal, "signal");
    code_.Line("");
    OverTimeBatch(kn_.prefix_batch, kn_.prefix, "prefix robustness");
  }

  void Monitor() const {
    const MonitorPlan& m = plan_.monitor;
    const std::string q = names_.Qualified(kn_.value);
    code_.Linef("/// The online monitor of `{}`: push(row) takes the next state row (state_dim",
                kn_.value);
    code_.Linef(
        "/// doubles) and returns rho({}, 0, e) over the e + 1 rows pushed so far, equal to",
        kn_.value);
    if (m.constant) {
      code_.Linef("/// `{}(rows, e + 1)` bit for bit. Constant memory and time per row.",
                  kn_.value);
    } else {
      code_.Linef("/// `{}(rows, e + 1)` bit for bit. It keeps every row and re-evaluates: outside",
                  kn_.value);
      code_.Linef("/// the constant-memory fragment ({}).", m.why_not);
    }
    if (plan_.finite_horizon()) {
      code_.Linef(
          "/// After row {} (the horizon) it returns that row's value and reads no more rows.",
          plan_.horizon);
    }
    code_.Open(fmt::format("struct {} {{", kn_.monitor));
    code_.Linef("static constexpr bool constant_memory = {};", m.constant ? "true" : "false");
    if (m.constant) {
      code_.Line("std::size_t count = 0;  // rows pushed");
      for (const auto& member : m.members) code_.Linef("double {} = {};", member.name, member.init);
      if (plan_.finite_horizon()) code_.Line("double held = 0.0;  // the value after the horizon");
      code_.Line("/// Forgets every row.");
      code_.Linef("void reset() noexcept {{ *this = {}(); }}", kn_.monitor);
      code_.Line("/// The robustness of the rows so far, with `row` the last.");
      code_.Open(fmt::format("double push({}) noexcept {{",
                             Param("const double*", "row", plan_.kernel.reads_state)));
      HeldAfterHorizon();
      if (plan_.kernel.reads_state) code_.Line("const double* const s = row;");
      code_.Line(m.uses_step ? "const std::size_t e = count++;  // this row's step" : "++count;");
      Arithmetic(false);
      AtomScaling();
      // An atom the monitor never reads (the left operand of a U[l,0]: not read anywhere).
      std::string text = m.value + " " + m.nan;
      for (const std::string& line : m.body) text += " " + line;
      for (const std::string& line : m.post) text += " " + line;
      for (NodeId j : plan_.kernel.atoms) {
        const std::string p = L(Role::kAtom, j);
        if (!std::regex_search(text, std::regex("\\b" + p + "\\b"))) {
          code_.Linef("static_cast<void>({});  // not read", p);
        }
      }
      for (const std::string& line : m.body) code_.Line(line);
      if (m.nan == "false") {
        code_.Linef("const double value = {};", m.value);
      } else {
        code_.Linef("const double value = {} ? {} : {};", m.nan, kNaN, m.value);
      }
      for (const std::string& line : m.post) code_.Line(line);
      if (plan_.finite_horizon()) {
        code_.Line("held = value + 0.0;");
        code_.Line("return held;");
      } else {
        code_.Line("return value + 0.0;");
      }
      code_.Close();
      code_.Close("};");
      return;
    }
    code_.Line("std::vector<double> rows;  // every row pushed so far");
    code_.Line("std::size_t count = 0;");
    if (plan_.needs_work()) code_.Line("std::vector<double> work;");
    if (plan_.finite_horizon()) code_.Line("double held = 0.0;  // the value after the horizon");
    code_.Line("/// Forgets every row.");
    code_.Open("void reset() noexcept {");
    code_.Line("rows.clear();");
    code_.Line("count = 0;");
    if (plan_.finite_horizon()) code_.Line("held = 0.0;");
    code_.Close();
    code_.Line(
        "/// The robustness of the rows so far, with `row` the last (NaN if memory runs out).");
    code_.Open("double push(const double* row) noexcept {");
    HeldAfterHorizon();
    code_.Open("try {");
    code_.Line("rows.insert(rows.end(), row, row + state_dim);");
    code_.Line("++count;");
    const std::string ret = plan_.finite_horizon() ? "return held = " : "return ";
    if (plan_.needs_work()) {
      code_.Linef("work.resize({}(count) + 1);", names_.Qualified(kn_.work_size));
      code_.Linef("{}{}(rows.data(), count, work.data());", ret, q);
    } else {
      code_.Linef("{}{}(rows.data(), count);", ret, q);
    }
    code_.Middle("} catch (...) {");
    code_.Linef("return {};", kNaN);
    code_.Close();
    code_.Close();
    code_.Close("};");
  }

  // The monitor's push past the horizon: the value is the one after row H, read no more.
  void HeldAfterHorizon() const {
    if (!plan_.finite_horizon()) return;
    code_.Open(fmt::format("if (count > {}u) {{  // horizon {}: rows past it are not read",
                           plan_.horizon, plan_.horizon));
    code_.Line("++count;");
    code_.Line("return held;");
    code_.Close();
  }

  // With work memory: the kernel `name` taking `work`, and the form that allocates it.
  // `reads`: the body reads `states`; `uses_work`: it reads `work`.
  void OverTimeFrame(const std::string& name, const std::vector<std::string>& doc, bool reads,
                     bool uses_work, const std::function<void()>& body) const {
    const bool work = plan_.needs_work();
    for (const std::string& line : doc) code_.Line(line);
    if (work) {
      code_.Linef("/// `work`: {}(n) doubles; NaN everywhere past n = {}.", kn_.work_size,
                  plan_.max_n);
    }
    std::vector<std::string> params = {Param("const double*", "states", reads), "std::size_t n",
                                       "double* out"};
    if (work) params.push_back(Param("double*", "work", uses_work));
    code_.OpenCall("inline void " + name, params, " noexcept {");
    if (work) {
      code_.Open(fmt::format("if (n > {}u) {{", plan_.max_n));
      code_.Linef("for (std::size_t k = 0; k < n; ++k) out[k] = {};", kNaN);
      code_.Line("return;");
      code_.Close();
    }
    body();
    code_.Close();
    if (!work) return;
    code_.Line("");
    code_.Linef("/// `{}(states, n, out, work)`, allocating the work memory (NaN if that fails).",
                name);
    code_.OpenCall("inline void " + name, {"const double* states", "std::size_t n", "double* out"},
                   " noexcept {");
    code_.Open("try {");
    code_.Linef("std::vector<double> work({}(n) + 1);", names_.Qualified(kn_.work_size));
    code_.Linef("{}(states, n, out, work.data());", names_.Qualified(name));
    code_.Middle("} catch (...) {");
    code_.Linef("for (std::size_t k = 0; k < n; ++k) out[k] = {};", kNaN);
    code_.Close();
    code_.Close();
  }

  void Signal() const {
    const std::vector<std::string> doc = {
        fmt::format("/// The robustness signal: out[t] = rho({}, t, n-1) for t = 0..n-1, the value",
                    kn_.value),
        fmt::format(
            "/// of every suffix (`{}(states + t * state_dim, n - t)`, bit for bit), in one",
            kn_.value),
        plan_.kernel.has_past || plan_.reversed
            ? "/// evaluation per suffix (the past before a suffix is not its own)."
            : "/// evaluation."};
    if (plan_.kernel.has_past || plan_.reversed) {
      // The sweep's value at step t reads the past before t: it is not the suffix's. One
      // evaluation per suffix (N^2).
      OverTimeFrame(kn_.signal, doc, true, /*uses_work=*/true, [&] {
        code_.Linef(
            "for (std::size_t t = 0; t < n; ++t) out[t] = {}(states + t * state_dim, "
            "n - t, work);",
            names_.Qualified(kn_.value));
      });
      return;
    }
    OverTimeFrame(kn_.signal, doc, plan_.kernel.reads_state, /*uses_work=*/true, [&] {
      const ExactAlgebra algebra;
      Body(algebra, /*leaves=*/false, ColumnOutput::kSignal);
    });
  }

  void Prefix() const {
    const std::vector<std::string> doc = {
        fmt::format(
            "/// The prefix robustness: out[t] = rho({}, 0, t) for t = 0..n-1, the value if",
            kn_.value),
        fmt::format("/// the trajectory ended at step t (`{}(states, t + 1)`, bit for bit).",
                    kn_.value)};
    // (The per-prefix evaluation passes `states` on, whether the formula reads them or not.)
    const bool reads =
        plan_.linear || plan_.reversed || plan_.pre_reads_end || plan_.kernel.reads_state;
    const bool uses_work = !plan_.linear || !plan_.monitor.constant;
    OverTimeFrame(kn_.prefix, doc, reads, uses_work, [&] {
      // Past the horizon H, rho(phi, 0, t) = rho(phi, 0, H): the prefixes up to H, then copies.
      if (plan_.finite_horizon()) code_.Line("const std::size_t rows = n;");
      ClampToHorizon();
      if (!plan_.linear && !plan_.reversed && !plan_.pre_reads_end) {
        const ExactAlgebra algebra;
        Body(algebra, /*leaves=*/false, ColumnOutput::kPrefix);
      } else if (plan_.monitor.constant) {
        code_.Linef("{} m;", kn_.monitor);
        code_.Line("for (std::size_t i = 0; i < n; ++i) out[i] = m.push(states + i * state_dim);");
      } else {
        code_.Linef("for (std::size_t i = 0; i < n; ++i) out[i] = {}(states, i + 1{});",
                    names_.Qualified(kn_.value), plan_.needs_work() ? ", work" : "");
      }
      if (plan_.finite_horizon()) {
        code_.Line("for (std::size_t i = n; i < rows; ++i) out[i] = out[n - 1];");
      }
    });
  }

  void OverTimeBatch(const std::string& batch, const std::string& single, const char* what) const {
    code_.Linef("/// The {} of `count` trajectories of n rows each, back to back:", what);
    code_.Linef("/// out + j * n receives {}(trajectory j).", single);
    code_.OpenCall("inline void " + batch,
                   {"const double* states", "std::size_t n", "std::size_t count", "double* out"},
                   " noexcept {");
    code_.Open("for (std::size_t j = 0; j < count; ++j) {");
    code_.Linef("{}(states + j * n * state_dim, n, out + j * n);", names_.Qualified(single));
    code_.Close();
    code_.Close();
  }

  // ---- the batch kernel -----------------------------------------------------------------

  // detail::NAME_lanes: one sweep of the batch kernel over 8 trajectories. It is kept out of
  // line: inlined into its caller (or cloned for a constant n), GCC 12 also stores every lane
  // array to the stack at every step (dead stores it does not remove), which makes the loop
  // 1.1 to 3.7x slower depending on where the stack lies (docs/codegen.md, "The batch
  // kernel"). `noipa` (GCC 8 and later) stops both the inlining and the cloning.
  void Lanes() const {
    const SqrtSplit& split = plan_.split;
    // With square roots after the sweep (argument_sweep.h), the split only for roots left.
    const ArgumentSweep* args = plan_.args.used ? &plan_.args : nullptr;
    const bool split_used = split.used && (args == nullptr || !args->roots.empty());
    bool reads_in_lanes = split_used ? split.reads_state_after : plan_.kernel.reads_state;
    if (args != nullptr) {
      reads_in_lanes = split_used ? args->reads_state_after
                                  : args->reads_state_before || args->reads_state_after;
    }
    const bool reads = plan_.kernel.reads_state;
    code_.Line("namespace detail {");
    code_.Linef("/// One sweep of `{}`: {} trajectories `row_stride` doubles apart, one per lane.",
                kn_.batch, kLanes);
    code_.Line("#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 8");
    code_.Line("__attribute__((noipa))");
    code_.Line("#elif defined(__GNUC__)");
    code_.Line("__attribute__((noinline))");
    code_.Line("#endif");
    code_.OpenCall("inline void " + kn_.lanes,
                   {Param("const double*", "states", reads), "std::size_t n",
                    Param("std::size_t", "row_stride", reads), "double* out"},
                   " noexcept {");
    // clang 14 versions a lane loop whose stride is a bare value (a parameter, or the rows
    // themselves when state_dim is 1) on `stride == 1`, and so runs its scalar copy; the
    // division, max and product leave it nothing to version on (docs/codegen.md, "The batch
    // kernel"), and none changes the value: row_stride is the rows times state_dim, and the
    // loop runs only for n >= 1. g++ keeps the parameter: computed, its van Herk lane loops ran
    // 8 % slower.
    if (reads) {
      code_.Line("#if defined(__clang__)");
      code_.Line("const std::size_t rows = row_stride / state_dim;");
      code_.Line("const std::size_t stride = (rows > 1 ? rows : 1) * state_dim;");
      code_.Line("#else");
      code_.Line("const std::size_t stride = row_stride;");
      code_.Line("#endif");
    }
    LaneAlgebra algebra;
    RecurrenceEmitter rec(model_, plan_, algebra, code_);
    // (The top layer stays in the loop here, top_layer.h: after it, clang 14's lanes spill.)
    rec.SweepArguments(args);
    rec.SweepState();
    if (args != nullptr) ArgumentState(*args, algebra);
    code_.Linef("double result[{}] = {{}};", kLanes);
    if (!plan_.flagged_atoms.empty()) {
      code_.Linef("double nan_seen[{}] = {{}};  // 1 after a NaN in an atom consumed at every step",
                  kLanes);
    }
    code_.Open("for (std::size_t i = n; i-- > 0;) {");
    if (plan_.sweep().needs_rem) {
      code_.Line("const std::size_t rem = n - 1 - i;  // steps after this one");
    }
    if (split_used) BeforeRoots(args);
    OpenLaneLoop();
    if (reads_in_lanes) code_.Line("const double* const s = states + l * stride + i * state_dim;");
    if (split_used) {
      AfterRoots(args);
    } else {
      Arithmetic(true, args != nullptr ? &args->needed : nullptr);
    }
    if (args != nullptr) {
      ArgumentReads(*args, [&](NodeId root) {
        return split_used ? L(Role::kLaneArith, root) + "[l]" : RootArgument(root);
      });
    }
    AtomScaling(args != nullptr ? &args->atoms : nullptr);
    rec.NanFlagUpdate();
    rec.Step();
    if (args != nullptr) {
      ArgumentStep(*args, rec, algebra);
    } else {
      code_.Linef("result[l] = {};", algebra.Result(rec.RootValue()));
    }
    code_.Close();
    rec.BlockEnds();
    code_.Close();
    if (args != nullptr) {
      code_.Open(fmt::format("for (std::size_t l = 0; l < {}; ++l) {{", kLanes));
      ArgumentsAfter(*args, rec, algebra);
      code_.Close();
    }
    // The result plus 0 or NaN (the result is never -0: `+ 0.0`). clang 14 SLP-vectorizes the
    // lanes from these stores; with the select `nan_seen[l] != 0 ? NaN : result[l]` there, it
    // took 4, 2 and 1 lanes at a time through the whole sweep and spilled (task 2's margins
    // 2.5x slower, the goal sequence 2.4x; docs/codegen.md, "The NaN flag").
    if (plan_.flagged_atoms.empty()) {
      code_.Linef("for (std::size_t l = 0; l < {}; ++l) out[l] = result[l];", kLanes);
    } else {
      code_.Linef("for (std::size_t l = 0; l < {}; ++l)", kLanes);
      code_.Linef("  out[l] = result[l] + (nan_seen[l] != 0 ? {} : 0.0);", kNaN);
    }
    code_.Close();
    code_.Line("}  // namespace detail");
  }

  // A lane loop of the batch kernel's time loop. For AVX2 (4 doubles a vector), clang 14
  // unrolls a short one fully and SLP-vectorizes the copies into a mix of 4-, 2- and 1-wide
  // operations with branches on the NaN flag; and once the loop before the roots is unrolled,
  // load PRE forwards lane 0 of the roots into the loop after them, whose loads become
  // loop-carried values, and clang does not vectorize that loop at all. Kept loops, its loop
  // vectorizer takes both 4 lanes at a time. With AVX-512 a kept loop was 1.5 to 11x slower
  // than g++: the vectorizer takes all 8 lanes in one iteration of a loop that stays (the
  // pragma also stops the unrolling after vectorization), so every lane array goes through
  // memory at every step, and it reads the state with gathers. Fully unrolled, the lane arrays
  // become registers and the SLP vectorizer mostly reads the state with plain loads
  // (docs/codegen.md, "The batch kernel"). Only clang sees the pragmas.
  void OpenLaneLoop() const {
    code_.Line("#if defined(__clang__) && defined(__AVX512F__)");
    code_.Line("#pragma clang loop unroll(full)");
    code_.Line("#elif defined(__clang__)");
    code_.Line("#pragma clang loop unroll(disable)");
    code_.Line("#endif");
    code_.Open(fmt::format("for (std::size_t l = 0; l < {}; ++l) {{", kLanes));
  }

  // The first lane loop and the roots (inside the time loop of the batch kernel); with `args`,
  // only what the sweep still needs (as BlockAtoms).
  void BeforeRoots(const ArgumentSweep* args = nullptr) const {
    const SqrtSplit& split = plan_.split;
    auto needed = [&](NodeId id) { return args == nullptr || args->needed[id]; };
    for (NodeId id : split.carried) {
      if (needed(id)) code_.Linef("double {}[{}];", L(Role::kLaneArith, id), kLanes);
    }
    for (NodeId id : split.roots) code_.Linef("double {}[{}];", L(Role::kLaneArith, id), kLanes);
    OpenLaneLoop();
    if (args != nullptr ? args->reads_state_before : split.reads_state_before) {
      code_.Line("const double* const s = states + l * stride + i * state_dim;");
    }
    for (NodeId id : plan_.kernel.scalars) {
      if (split.after[id] || model_.arith.node(id).op == ScalarOp::kState) continue;
      if (plan_.folded[id] || !needed(id)) continue;
      Statement(id, false);
    }
    for (NodeId id : split.carried) {
      if (needed(id)) code_.Linef("{}[l] = {};", L(Role::kLaneArith, id), L(Role::kArith, id));
    }
    for (NodeId id : split.roots) {
      code_.Linef("{}[l] = {};  // the argument", L(Role::kLaneArith, id), RootArgument(id));
    }
    code_.Close();
    for (NodeId id : args != nullptr ? args->roots : split.roots) {
      code_.Linef("detail::sqrt_lanes({});", L(Role::kLaneArith, id));
    }
  }

  // The start of the second lane loop: the carried values and roots, the rest of the
  // arithmetic (with `args`, what the sweep still needs).
  void AfterRoots(const ArgumentSweep* args = nullptr) const {
    const SqrtSplit& split = plan_.split;
    auto needed = [&](NodeId id) { return args == nullptr || args->needed[id]; };
    for (NodeId id : split.carried) {
      if (!needed(id)) continue;
      code_.Linef("const double {} = {}[l];", L(Role::kArith, id), L(Role::kLaneArith, id));
    }
    for (NodeId id : plan_.kernel.scalars) {
      if (!split.after[id] || plan_.folded[id] || !needed(id)) continue;
      if (model_.arith.node(id).op == ScalarOp::kSqrt) {
        code_.Linef("const double {} = {}[l];", L(Role::kArith, id), L(Role::kLaneArith, id));
      } else {
        Statement(id, false);
      }
    }
  }

  void Batch() const {
    code_.Linef("/// `count` trajectories of n rows each, back to back: out[j] = {}(trajectory j).",
                kn_.value);
    code_.Linef("/// Runs {} trajectories per sweep, one per lane, so the compiler can vectorize.",
                kLanes);
    code_.OpenCall("inline void " + kn_.batch,
                   {"const double* states", "std::size_t n", "std::size_t count", "double* out"},
                   " noexcept {");
    code_.Line("const std::size_t stride = n * state_dim;");
    ClampToHorizon();
    // (A remainder loop that starts where the full groups end keeps GCC's
    // -Waggressive-loop-optimizations quiet when n and count are constants.)
    code_.Linef("const std::size_t full = n > 0 ? count - count % {} : 0;", kLanes);
    code_.Open(fmt::format("for (std::size_t j = 0; j < full; j += {}) {{", kLanes));
    code_.Linef("detail::{}(states + j * stride, n, stride, out + j);", kn_.lanes);
    code_.Close();
    code_.Linef("for (std::size_t j = full; j < count; ++j) out[j] = {}(states + j * stride, n);",
                names_.Qualified(kn_.value));
    code_.Close();
  }

  void AllocatingWrappers() const {
    const std::string q = names_.Qualified(kn_.value);
    code_.Linef("/// rho({}, 0, n-1), allocating the work memory (NaN if that fails).", kn_.value);
    code_.Open(fmt::format("inline double {}(const double* states, std::size_t n) noexcept {{",
                           kn_.value));
    code_.Open("try {");
    code_.Linef("std::vector<double> work({}({}) + 1);", names_.Qualified(kn_.work_size), Rows());
    code_.Linef("return {}(states, n, work.data());", q);
    code_.Middle("} catch (...) {");
    code_.Linef("return {};", kNaN);
    code_.Close();
    code_.Close();
    code_.Line("");
    code_.Linef("/// `count` trajectories of n rows each, back to back: out[j] = {}(trajectory j).",
                kn_.value);
    code_.OpenCall("inline void " + kn_.batch,
                   {"const double* states", "std::size_t n", "std::size_t count", "double* out"},
                   " noexcept {");
    code_.Open("try {");
    code_.Linef("std::vector<double> work({}({}) + 1);", names_.Qualified(kn_.work_size), Rows());
    code_.Open("for (std::size_t j = 0; j < count; ++j) {");
    code_.Linef("out[j] = n == 0 ? {}", kNaN);
    code_.Linef("             : {}(states + j * n * state_dim, n, work.data());", q);
    code_.Close();
    code_.Middle("} catch (...) {");
    code_.Linef("for (std::size_t j = 0; j < count; ++j) out[j] = {};", kNaN);
    code_.Close();
    code_.Close();
  }

  // ---- the generic evaluation and its kernels -------------------------------------------

  void Eval() const {
    const bool work_used = !plan_.linear || plan_.needs_work();
    code_.Linef("/// The {} of `{}` on values with the min/max of context C.",
                plan_.linear ? "backward sweep" : "column evaluation", kn_.value);
    code_.Line("template <class C>");
    code_.OpenCall("inline gv " + kn_.eval,
                   {Param("const double*", "states", plan_.kernel.reads_state), "std::size_t n",
                    "C& cx", Param("double*", "work", work_used)},
                   " noexcept {");
    const GenericAlgebra algebra;
    Body(algebra, /*leaves=*/true);
    code_.Close();
  }

  void Vjp() const {
    const std::size_t k = plan_.kernel.atoms.size();
    std::vector<AdjointSeed> seeds;
    for (std::size_t j = 0; j < k; ++j) {
      const Atom& atom = model_.atoms[plan_.kernel.atoms[j]];
      std::string w = fmt::format("w[{}]", j);
      if (atom.scale != 1) w += " * " + CppDouble(1 / atom.scale);
      seeds.push_back({atom.margin, w});
    }
    const std::vector<std::string> body =
        EmitAdjointCode(model_.arith, plan_.kernel.scalars, seeds, "g", &plan_.loops.by_root);
    auto uses = [&](const std::string& what) {
      return std::any_of(body.begin(), body.end(),
                         [&](const std::string& l) { return l.find(what) != std::string::npos; });
    };
    code_.Linef("/// Adds sum over j of w[j] * d(atom j of {}) / d(state row s) to g.", kn_.value);
    code_.OpenCall("inline void " + kn_.vjp,
                   {Param("const double*", "s", uses("s[")),
                    Param("const double*", "w", uses("w[")), Param("double*", "g", uses("g["))},
                   " noexcept {");
    code_.Append(body);
    code_.Close();
  }

  void GenericKernels(KernelSet set) const {
    const std::string& name = kn_.value;
    const std::size_t k = plan_.kernel.atoms.size();
    const std::string ops = "detail::" + kn_.ops, eval_size = "detail::" + kn_.eval_size;
    code_.Line("namespace detail {");
    code_.Linef("/// Formula operations `{}` performs at most for n steps (the tape's length).",
                kn_.eval);
    code_.Linef("inline constexpr std::size_t {}({}) noexcept {{ return {}; }}", kn_.ops,
                plan_.tape_ops.IsConstant() ? "std::size_t" : "std::size_t n",
                plan_.tape_ops.Cpp());
    code_.Linef("/// Doubles of work memory `{}` needs for n steps.", kn_.eval);
    code_.Linef("inline constexpr std::size_t {}({}) noexcept {{ return {}; }}", kn_.eval_size,
                plan_.eval_doubles.IsConstant() ? "std::size_t" : "std::size_t n",
                plan_.eval_doubles.Cpp());
    code_.Line("");
    PreFunctions(/*generic=*/true);
    Eval();
    if (k > 0) {
      code_.Line("");
      Vjp();
    }
    code_.Line("}  // namespace detail");
    code_.Line("");
    // Work size.
    if (set == KernelSet::kGrad) {
      code_.Linef("/// Doubles of work memory `{}(states, n, grad, work)` needs for n steps.",
                  kn_.grad);
    } else {
      code_.Linef("/// Doubles of work memory `{}(states, n, grad, work)` and", kn_.grad);
      code_.Linef("/// `{}(states, n, beta, grad, work)` need for n steps.", kn_.smooth_grad);
    }
    code_.Linef("/// SIZE_MAX past n = {} (the kernels then return NaN).", plan_.max_n);
    code_.Open(fmt::format("inline constexpr std::size_t {}({}) noexcept {{", kn_.grad_work_size,
                           plan_.grad_doubles.IsConstant() ? "std::size_t" : "std::size_t n"));
    code_.Line(SizeReturn(plan_.grad_doubles));
    code_.Close();
    code_.Line("");
    // The exact gradient.
    code_.Linef("/// rho({}, 0, n-1), and its subgradient in grad (n x state_dim, row-major): the",
                name);
    code_.Line("/// gradient of the atom value the min/max recurrences select (ties: the first");
    code_.Linef("/// operand). `work`: {}(n) doubles. NaN (and a NaN gradient) when a",
                kn_.grad_work_size);
    code_.Line(
        "/// read state is NaN; NaN (grad untouched) when n == 0 or past the work size limit.");
    code_.OpenCall("inline double " + kn_.grad,
                   {"const double* states", "std::size_t n", "double* grad", "double* work"},
                   " noexcept {");
    code_.Linef("if ({}) return {};", TooLong(), kNaN);
    const std::string grad_size = GradRowsAndClamp();
    code_.Line("detail::hard_ctx cx;");
    code_.Linef("const detail::gv r = detail::{}(states, n, cx, work);", kn_.eval);
    code_.Line("const double fill = r.v != r.v ? r.v : 0.0;");
    code_.Linef("for (std::size_t k = 0; k < {}; ++k) grad[k] = fill;", grad_size);
    if (k > 0) {
      code_.Open("if (r.c != 0.0 && r.v == r.v) {");
      code_.Line("const std::size_t code = static_cast<std::size_t>(std::fabs(r.c)) - 1;");
      code_.Linef("const std::size_t t = code / {0}, j = code % {0};", k);
      code_.Linef("double* const w = work + {}(n);", eval_size);
      code_.Linef("for (std::size_t k = 0; k < {}; ++k) w[k] = 0.0;", k);
      code_.Line("w[j] = r.c < 0.0 ? -1.0 : 1.0;");
      code_.Linef("detail::{}(states + t * state_dim, w, grad + t * state_dim);", kn_.vjp);
      code_.Close();
    }
    code_.Line("return r.v;");
    code_.Close();
    code_.Line("");
    Explain();
    if (set == KernelSet::kGrad) return;
    code_.Line("");
    // The smooth value.
    code_.Linef("/// The smooth robustness: the recurrences of `{}` with every min/max replaced by",
                name);
    code_.Line("/// the soft-min/max of temperature beta (finite, > 0); NaN when n == 0 or a read");
    code_.Linef("/// state is NaN. |{} - {}| <= ({}) / beta.", kn_.smooth, name,
                plan_.bound.Text());
    code_.OpenCall("inline double " + kn_.smooth,
                   {"const double* states", "std::size_t n", "double beta"}, " noexcept {");
    code_.Linef("if ({}) return {};", TooLong(), kNaN);
    ClampToHorizon();
    code_.Line("detail::soft_ctx cx{beta};");
    if (plan_.linear && !plan_.needs_work()) {
      code_.Linef("return detail::{}(states, n, cx, nullptr).v;", kn_.eval);
    } else {
      code_.Open("try {");
      code_.Linef("std::vector<double> work({}(n) + 1);", eval_size);
      code_.Linef("return detail::{}(states, n, cx, work.data()).v;", kn_.eval);
      code_.Middle("} catch (...) {");
      code_.Linef("return {};", kNaN);
      code_.Close();
    }
    code_.Close();
    code_.Line("");
    // The smooth gradient.
    code_.Linef("/// {}(states, n, beta) and its gradient in grad (n x state_dim, row-major);",
                kn_.smooth);
    code_.Linef("/// `work`: {}(n) doubles. NaN (and a NaN gradient) as {}.", kn_.grad_work_size,
                kn_.smooth);
    code_.OpenCall(
        "inline double " + kn_.smooth_grad,
        {"const double* states", "std::size_t n", "double beta", "double* grad", "double* work"},
        " noexcept {");
    code_.Linef("if ({}) return {};", TooLong(), kNaN);
    const std::string smooth_grad_size = GradRowsAndClamp();
    code_.Linef("double* const tape = work + {}(n);", eval_size);
    code_.Linef("double* const adj = tape + 4 * {}(n);", ops);
    code_.Linef("const std::size_t base = 1 + n * {};  // codes: 0 constant, then atoms, then ops",
                k);
    code_.Line("detail::tape_ctx cx{beta, tape, static_cast<double>(base), 0};");
    code_.Linef("const detail::gv r = detail::{}(states, n, cx, work);", kn_.eval);
    code_.Line("const double fill = r.v != r.v ? r.v : 0.0;");
    code_.Linef("for (std::size_t k = 0; k < {}; ++k) grad[k] = fill;", smooth_grad_size);
    code_.Line("if (r.v != r.v) return r.v;");
    code_.Line("for (std::size_t k = 0; k < base + cx.next; ++k) adj[k] = 0.0;");
    code_.Line("adj[static_cast<std::size_t>(std::fabs(r.c))] = r.c < 0.0 ? -1.0 : 1.0;");
    code_.Open("for (std::size_t k = cx.next; k-- > 0;) {");
    code_.Line("const double* const e = tape + 4 * k;");
    code_.Line("const double a = adj[base + k];");
    code_.Line("adj[static_cast<std::size_t>(e[0])] += e[1] * a;");
    code_.Line("adj[static_cast<std::size_t>(e[2])] += e[3] * a;");
    code_.Close();
    if (k > 0) {
      code_.Open("for (std::size_t i = 0; i < n; ++i) {");
      code_.Linef("detail::{}(states + i * state_dim, adj + 1 + i * {}, grad + i * state_dim);",
                  kn_.vjp, k);
      code_.Close();
    }
    code_.Line("return r.v;");
    code_.Close();
  }

  // A gradient kernel's start past the horizon: it evaluates min(n, H + 1) rows but fills the
  // gradient of all n (rows past H do not change the value). Returns the gradient's size.
  std::string GradRowsAndClamp() const {
    if (!plan_.finite_horizon()) return "n * state_dim";
    code_.Line("const std::size_t rows = n;");
    ClampToHorizon();
    return "rows * state_dim";
  }

  // NAME_explain: the exact generic evaluation, whose result's code names the atom value the
  // min/max recurrences selected (the one NAME_grad differentiates).
  void Explain() const {
    const std::size_t k = plan_.kernel.atoms.size();
    code_.Linef("/// rho({}, 0, n-1) and why: the atom, step and sign of the value the min/max",
                kn_.value);
    code_.Linef("/// recurrences select (ties: the first operand), as {} follows it. `work`:",
                kn_.grad);
    code_.Linef("/// {}(n) doubles. found == false for a constant, NaN, n == 0 or past the limit.",
                kn_.grad_work_size);
    code_.OpenCall("inline Explanation " + kn_.explain,
                   {"const double* states", "std::size_t n", "double* work"}, " noexcept {");
    code_.Linef("Explanation x{{{}, false, 0, 0, false}};", kNaN);
    code_.Linef("if ({}) return x;", TooLong());
    ClampToHorizon();
    code_.Line("detail::hard_ctx cx;");
    code_.Linef("const detail::gv r = detail::{}(states, n, cx, work);", kn_.eval);
    code_.Line("x.value = r.v + 0.0;");
    if (k > 0) {
      std::string table;
      for (NodeId j : plan_.kernel.atoms) table += (table.empty() ? "" : ", ") + std::to_string(j);
      code_.Open("if (r.c != 0.0 && r.v == r.v) {");
      code_.Linef("constexpr std::size_t atom_of[{}] = {{{}}};  // slot -> atoms[]", k, table);
      code_.Line("const std::size_t code = static_cast<std::size_t>(std::fabs(r.c)) - 1;");
      code_.Line("x.found = true;");
      code_.Linef("x.step = code / {};", k);
      code_.Linef("x.atom = atom_of[code % {}];", k);
      code_.Line("x.negated = r.c < 0.0;");
      code_.Close();
    }
    code_.Line("return x;");
    code_.Close();
    code_.Line("");
    code_.Linef("/// `{}(states, n, work)`, allocating the work memory (value NaN if that fails).",
                kn_.explain);
    code_.OpenCall("inline Explanation " + kn_.explain, {"const double* states", "std::size_t n"},
                   " noexcept {");
    code_.Open("try {");
    code_.Linef("std::vector<double> work({}({}) + 1);", names_.Qualified(kn_.grad_work_size),
                Rows());
    code_.Linef("return {}(states, n, work.data());", names_.Qualified(kn_.explain));
    code_.Middle("} catch (...) {");
    code_.Linef("return Explanation{{{}, false, 0, 0, false}};", kNaN);
    code_.Close();
    code_.Close();
  }

  // ---- the spec type --------------------------------------------------------------------

  void SpecType(KernelSet set) const {
    auto q = [&](const std::string& n) { return names_.Qualified(n); };
    code_.Linef("/// `{}` as a type, for templates that take a spec as a parameter.", kn_.value);
    code_.Open(fmt::format("struct {} {{", kn_.spec));
    code_.Linef("static constexpr std::size_t state_dim = ::{}::state_dim;", names_.ns());
    code_.Linef("static constexpr const char* name = \"{}\";", kn_.value);
    // The source text in literals of at most 80 bytes each (so lines keep to the width).
    const std::string& text = plan_.def->text;
    if (text.size() <= 40) {
      code_.Linef("static constexpr const char* source = \"{}\";", CppStringBody(text));
    } else {
      code_.Line("static constexpr const char* source =");
      for (std::size_t at = 0; at < text.size(); at += 80) {
        code_.Linef("    \"{}\"{}", CppStringBody(text.substr(at, 80)),
                    at + 80 < text.size() ? "" : ";");
      }
    }
    code_.Linef("static constexpr bool linear_time = {};", plan_.linear ? "true" : "false");
    code_.Linef("using monitor = {};  // the online monitor", kn_.monitor);
    code_.Open("static double robustness(const double* states, std::size_t n) noexcept {");
    code_.Linef("return {}(states, n);", q(kn_.value));
    code_.Close();
    code_.OpenCall("static void batch",
                   {"const double* states", "std::size_t n", "std::size_t count", "double* out"},
                   " noexcept {");
    code_.Linef("{}(states, n, count, out);", q(kn_.batch));
    code_.Close();
    code_.Linef("static std::size_t work_size(std::size_t n) noexcept {{ return {}(n); }}",
                q(kn_.work_size));
    code_.OpenCall("static double robustness",
                   {"const double* states", "std::size_t n", "double* work"}, " noexcept {");
    code_.Linef("return {}(states, n, work);", q(kn_.value));
    code_.Close();
    code_.OpenCall("static void signal", {"const double* states", "std::size_t n", "double* out"},
                   " noexcept {");
    code_.Linef("{}(states, n, out);", q(kn_.signal));
    code_.Close();
    code_.OpenCall("static void prefix", {"const double* states", "std::size_t n", "double* out"},
                   " noexcept {");
    code_.Linef("{}(states, n, out);", q(kn_.prefix));
    code_.Close();
    if (set == KernelSet::kExact) {
      code_.Close("};");
      return;
    }
    code_.Open("static std::size_t grad_work_size(std::size_t n) noexcept {");
    code_.Linef("return {}(n);", q(kn_.grad_work_size));
    code_.Close();
    code_.OpenCall("static double grad",
                   {"const double* states", "std::size_t n", "double* g", "double* work"},
                   " noexcept {");
    code_.Linef("return {}(states, n, g, work);", q(kn_.grad));
    code_.Close();
    if (set == KernelSet::kGrad) {
      code_.Close("};");
      return;
    }
    code_.OpenCall("static double smooth", {"const double* states", "std::size_t n", "double beta"},
                   " noexcept {");
    code_.Linef("return {}(states, n, beta);", q(kn_.smooth));
    code_.Close();
    code_.OpenCall(
        "static double smooth_grad",
        {"const double* states", "std::size_t n", "double beta", "double* g", "double* work"},
        " noexcept {");
    code_.Linef("return {}(states, n, beta, g, work);", q(kn_.smooth_grad));
    code_.Close();
    code_.Close("};");
  }

  // ---- the key --------------------------------------------------------------------------

  void Key() const {
    // Entries `//   name  text`, the text cut to fit the line.
    auto entry = [&](const std::string& var, const std::string& text) {
      const std::size_t room = CodeWriter::kColumns - 14;
      const std::string t = CppCommentText(text);
      code_.Linef("//   {:<8} {}", var, t.size() > room ? t.substr(0, room - 3) + "..." : t);
    };
    code_.Linef("// {} = {}", kn_.value,
                Clip(CppCommentText(plan_.def->text), CodeWriter::kColumns - 6 - kn_.value.size()));
    code_.Linef("// Kernel class: {}{}.", DescribeClass(plan_.kernel.kind), DescribePasses(plan_));
    if (plan_.reversed) {
      code_.Line("// (Its nodes are the mirror's: X and Y, F and O, G and H, U and S swapped.)");
    }
    code_.Line("// Key (variables of the kernels and what they stand for):");
    std::vector<std::uint32_t> components;
    for (NodeId id : plan_.kernel.scalars) {
      const ScalarNode& n = model_.arith.node(id);
      if (n.op == ScalarOp::kState) components.push_back(n.index);
    }
    std::sort(components.begin(), components.end());
    for (std::uint32_t c : components) {
      entry(fmt::format("s[{}]", c), model_.ComponentName(c));
    }
    for (const auto& [root, r] : plan_.loops.by_root) {  // the components a loop reads
      for (const LoopRun& run : r.runs) {
        for (const LoopLeaf& leaf : run.leaves) {
          if (leaf.kind != LoopLeaf::kIndexed || leaf.stride == 0) continue;
          const auto last = static_cast<std::uint32_t>(
              leaf.base + static_cast<std::int64_t>(run.count - 1) * leaf.stride);
          const auto first = static_cast<std::uint32_t>(leaf.base);
          entry(fmt::format("s[{}..{}]", first, last),
                fmt::format("{} .. {} (in a loop of a{})", model_.ComponentName(first),
                            model_.ComponentName(last), root));
        }
      }
    }
    for (NodeId j : plan_.kernel.atoms) entry(L(Role::kAtom, j), model_.atoms[j].text);
    for (NodeId id : plan_.kernel.nodes) {
      if (!IsLeaf(Node(id).op)) entry(KeyName(id), KeyText(id));
    }
    for (const TimePass& pass : plan_.passes) {
      for (NodeId id : pass.stored) {
        entry(L(Role::kStepValues, id),
              KeyName(id) + (pass.forward ? " at every row (from a forward pass)"
                                          : " at every row (from a backward pass)"));
      }
    }
  }

  // A node's variable in the key: its value's name (g for an unbounded F/G's running value,
  // also for an unbounded O/H, which the forward pass runs as their mirrors F/G; u and tv for
  // the states that are an unbounded U's and a T's values, top_layer.h, ValueIsState).
  std::string KeyName(NodeId id) const {
    const FormulaNode& n = plan_.graph[id];
    switch (n.op) {
      case FormulaOp::kTrue:
        return "true";
      case FormulaOp::kFalse:
        return "false";
      case FormulaOp::kAtom:
        return L(Role::kAtom, n.a);
      case FormulaOp::kEventually:
      case FormulaOp::kAlways:
        return L(n.bounded ? Role::kValue : Role::kAccum, id);
      case FormulaOp::kUntil:
      case FormulaOp::kThen:  // the sweep's state, when that is the value (RecurrenceEmitter::Val)
        if (!plan_.linear || !ValueIsState(plan_, id)) return L(Role::kValue, id);
        return L(n.op == FormulaOp::kUntil ? Role::kUntil : Role::kThenValue, id);
      default:
        return L(Role::kValue, id);
    }
  }

  // The node's operator over its operands' variables: `g5 && g6`, `F[0, 9] p0`.
  std::string KeyText(NodeId id) const {
    const FormulaNode& n = Node(id);
    const std::string a = IsLeaf(n.op) ? "" : KeyName(n.a);
    const std::string b = IsBinary(n.op) ? KeyName(n.b) : "";
    const std::string bounds = n.bounded ? fmt::format("[{}, {}]", n.lo, n.hi) : "";
    switch (n.op) {
      case FormulaOp::kNot:
        return "!" + a;
      case FormulaOp::kAnd:
        return a + " && " + b;
      case FormulaOp::kOr:
        return a + " || " + b;
      case FormulaOp::kImplies:
        return a + " -> " + b;
      case FormulaOp::kNext:
        return "X " + a;
      case FormulaOp::kEventually:
        return "F" + bounds + " " + a;
      case FormulaOp::kAlways:
        return "G" + bounds + " " + a;
      case FormulaOp::kUntil:
        return a + " U" + bounds + " " + b;
      case FormulaOp::kThen:
        return a + " T " + b;
      case FormulaOp::kPrevious:
        return "Y " + a;
      case FormulaOp::kOnce:
        return "O" + bounds + " " + a;
      case FormulaOp::kHistorically:
        return "H" + bounds + " " + a;
      case FormulaOp::kSince:
        return a + " S" + bounds + " " + b;
      case FormulaOp::kSinceThen:
        return a + " (T's mirror) " + b;
      default:
        return KeyName(id);
    }
  }

  static std::string Clip(const std::string& text, std::size_t room) {
    return text.size() > room ? text.substr(0, room - 3) + "..." : text;
  }

 private:
  const FormulaNode& Node(NodeId id) const { return model_.formulas.node(id); }

  const Model& model_;
  const FormulaPlan& plan_;
  // When this printer prints a pre-pass's function (pre_fn_): the formula's kernel plan (its
  // atoms' derivative codes), and whether its rows are read from the last (flip_, see Sub).
  const KernelPlan* codes_ = nullptr;
  bool flip_ = false;
  bool pre_fn_ = false;
  // The formula's pre-pass functions by pass (NumberPrePasses), shared by its printers (a
  // pre-pass's printer takes its caller's, Sub).
  std::shared_ptr<std::map<const PrePass*, int>> pre_index_ =
      std::make_shared<std::map<const PrePass*, int>>();
  const Names& names_;
  const KernelNames& kn_;
  CodeWriter& code_;
};

}  // namespace

void PrintKey(const FormulaKernels& k, CodeWriter& code) { Printer(k, code).Key(); }
void PrintExactKernels(const FormulaKernels& k, const FormulaKernels& value, CodeWriter& code) {
  Printer(value, code).ExactKernels();
  Printer(k, code).OverTime();
}
void PrintGenericKernels(const FormulaKernels& k, CodeWriter& code, KernelSet set) {
  Printer(k, code).GenericKernels(set);
}
void PrintSpecType(const FormulaKernels& k, KernelSet set, CodeWriter& code) {
  Printer(k, code).SpecType(set);
}

}  // namespace tltl
