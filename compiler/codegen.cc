// The code generator. A linear formula becomes one backward sweep over time: per step the
// atoms are evaluated, then every formula node is updated children-first by a min/max
// recurrence (docs/codegen.md derives them from the semantics). Other formulas are evaluated
// column by column (one window end at a time) in caller work memory. All code is
// straight-line apart from loops whose trip counts depend only on n and the time index.
#include "codegen.h"

#include <cmath>
#include <map>
#include <vector>

#include <fmt/format.h>

#include "code_writer.h"
#include "codegen_grad.h"
#include "derivative.h"  // gradient kernels (issue 6)
#include "kernel_plan.h"
#include "summary.h"

namespace tltl {

std::string CppDouble(double v) {
  if (std::isinf(v)) return v > 0 ? "detail::inf" : "(-detail::inf)";
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  if (s[0] == '-') s = "(" + s + ")";
  return s;
}

std::string CppStringBody(std::string_view text) {
  std::string out;
  for (char c : text) {
    unsigned char b = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (b < 0x20 || b >= 0x7f) {
      out += fmt::format("\\{:03o}", b);
    } else {
      out += c;
    }
  }
  return out;
}

namespace {

constexpr int kLanes = 8;

using Code = CodeWriter;

// Emits the kernels of one formula.
class KernelEmitter {
 public:
  KernelEmitter(const Model& model, const FormulaDef& def, Code& code)
      : model_(model), def_(def), plan_(PlanKernel(model, def.root)), code_(code) {
    rho_inf_ = std::isinf(model.rho_max);
    for (NodeId id : plan_.nodes) {
      const FormulaNode& n = Node(id);
      if (!n.bounded) continue;
      std::int64_t size = n.hi + 1;
      if (UsesVanHerk(n)) {
        const std::int64_t width = n.hi - n.lo + 1;
        buffer_doubles_ += width + 1 + (n.lo > 0 ? n.lo + 1 : 0);
        continue;
      }
      buffer_doubles_ += n.op == FormulaOp::kUntil ? 2 * size : size;
    }
    linear_ = plan_.kind == KernelClass::kLinear;
    stack_buffers_ = linear_ && buffer_doubles_ <= kMaxStackBuffer;
    if (linear_) PlanNanFlag();
  }

  const KernelPlan& plan() const { return plan_; }

  /// What one step of the linear sweep costs as emitted: the atoms' arithmetic (from the
  /// plan) plus each node's recurrence, with the NaN flag's simplifications. A van Herk
  /// window's run and block end (each done in W - 1 of W steps) count 1 each.
  StepCost SweepCost() const {
    StepCost c = plan_.cost;
    for (NodeId id : plan_.nodes) {
      const FormulaNode& n = Node(id);
      const int lo = static_cast<int>(n.lo);
      const int hi = static_cast<int>(n.hi);
      const int width = hi - lo + 1;
      switch (n.op) {
        case FormulaOp::kNot:
          ++c.addsub;
          break;
        case FormulaOp::kAnd:
        case FormulaOp::kOr:
          ++c.minmax;
          break;
        case FormulaOp::kImplies:
          ++c.addsub, ++c.minmax;
          break;
        case FormulaOp::kNext:
          ++c.state_doubles;
          break;
        case FormulaOp::kEventually:
        case FormulaOp::kAlways:
          if (!n.bounded) {
            ++c.minmax, ++c.state_doubles;
          } else if (UsesVanHerk(n)) {
            c.minmax += 3;
            c.state_doubles += width + 2 + (lo > 0 ? lo + 1 : 0);
          } else {
            c.minmax += hi - lo;
            c.state_doubles += hi + 1;
          }
          break;
        case FormulaOp::kUntil:
          if (!n.bounded) {
            c.minmax += rho_inf_ ? 2 : 4;
            ++c.state_doubles;
          } else {
            c.minmax += 3 * width + lo - 1;
            c.state_doubles += 2 * (hi + 1);
          }
          break;
        case FormulaOp::kThen:
          c.minmax += IsCovered(id) && rho_inf_ ? 3 : 5;
          c.state_doubles += 2;
          break;
        default:
          break;
      }
    }
    if (!flagged_atoms_.empty()) ++c.state_doubles;  // nan_seen
    return c;
  }

  // covered_ is planned for linear kernels only.
  bool IsCovered(NodeId id) const { return id < covered_.size() && covered_[id]; }

  /// The banner's cost line of this formula.
  std::string CostLine() const {
    const StepCost c = SweepCost();
    std::string nan_checks;
    if (!flagged_atoms_.empty()) {
      nan_checks = fmt::format(", {} NaN check{}", (flagged_atoms_.size() + 1) / 2,
                               flagged_atoms_.size() > 2 ? "s" : "");
    }
    return fmt::format(
        "{} sqrt, {} min/max, {} add/sub, {} mul/div, {} other math{}; {} doubles of state", c.sqrt,
        c.minmax, c.addsub, c.muldiv, c.transcendental, nan_checks, c.state_doubles);
  }
  bool needs_work() const { return !stack_buffers_; }

  void Emit() {
    const std::string& name = def_.name;
    code_.Linef("// {} = {}", name, def_.text);
    code_.Linef("// Kernel class: {}.", DescribeClass(plan_.kind));
    if (linear_ && stack_buffers_) {
      EmitLinearSingle(/*with_work=*/false);
      code_.Line("");
      code_.Linef("/// Work memory (in doubles) `{}(states, n, work)` needs: none.", name);
      code_.Linef("inline constexpr std::size_t {}_work_size(std::size_t) noexcept {{ return 0; }}",
                  name);
      code_.Line("");
      code_.Linef("/// The same as `{}(states, n)`; `work` is not used.", name);
      code_.Linef("inline double {}(const double* states, std::size_t n, double*) noexcept {{",
                  name);
      code_.Linef("  return {}(states, n);", Q(name));
      code_.Line("}");
      code_.Line("");
      EmitLinearBatch();
    } else {
      EmitWorkSize();
      code_.Line("");
      if (linear_) {
        EmitLinearSingle(/*with_work=*/true);
      } else {
        EmitQuadratic();
      }
      code_.Line("");
      EmitAllocatingWrappers();
    }
    code_.Line("");
    // Gradient and smooth kernels (codegen_grad.cc, issue 6).
    for (const std::string& line : GradKernelLines(model_, def_, ns_)) code_.Line(line);
    code_.Line("");
    EmitSpecType();
  }

 private:
  const FormulaNode& Node(NodeId id) const { return model_.formulas.node(id); }

  std::string Rho() const { return "detail::rho_max"; }

  // Bounded F and G windows wider than this use van Herk/Gil-Werman instead of a scan: the
  // window benchmark (docs/window-benchmark.md) measured the scan best for 2 values, a tie at
  // 4 and van Herk 3.4x faster at 8 (its cost per step does not grow with the width).
  static constexpr std::int64_t kVanHerkMinWidth = 5;
  static bool UsesVanHerk(const FormulaNode& n) {
    return n.bounded && (n.op == FormulaOp::kEventually || n.op == FormulaOp::kAlways) &&
           n.hi - n.lo + 1 >= kVanHerkMinWidth;
  }

  // The sweep's NaN flag. The semantics' min and max propagate NaN, so rho(phi, 0, n-1) is NaN
  // exactly when some value it consumes is NaN. An atom that is consumed at every time step
  // (e.g. under an unbounded F or G of the root) can be checked once per step into a flag
  // instead, and every node built only from such atoms ("NaN-covered") can then use the plain
  // one-instruction min/max: while the flag is clear its values are never NaN, and when it is
  // set the result is NaN anyway. Uncovered nodes keep the propagating min/max.
  void PlanNanFlag() {
    const std::size_t size = model_.formulas.nodes().size();
    std::vector<bool> at_zero(size, false);  // consumed at step 0 of the window [0, n-1]
    std::vector<bool> always(size, false);   // consumed at every step 0 .. n-1
    at_zero[plan_.root] = true;
    for (auto it = plan_.nodes.rbegin(); it != plan_.nodes.rend(); ++it) {  // parents first
      const NodeId id = *it;
      const FormulaNode& n = Node(id);
      auto pass = [&](NodeId child, bool zero, bool all) {
        if (zero) at_zero[child] = true;
        if (all) always[child] = true;
      };
      const bool zero = at_zero[id];
      const bool all = always[id];
      switch (n.op) {
        case FormulaOp::kNot:
        case FormulaOp::kAnd:
        case FormulaOp::kOr:
        case FormulaOp::kImplies:
          pass(n.a, zero, all);
          if (IsBinary(n.op)) pass(n.b, zero, all);
          break;
        case FormulaOp::kEventually:
        case FormulaOp::kAlways:
          // Unbounded at step t: the operand at t .. n-1. Bounded [l, h]: at t+l .. t+h.
          if (!n.bounded) {
            pass(n.a, zero || all, zero || all);
          } else if (n.lo == 0) {
            pass(n.a, zero, all);
          }
          break;
        case FormulaOp::kUntil:
        case FormulaOp::kThen:
          // The right operand at t' in the window; the left one never at the last step.
          if (!n.bounded) {
            pass(n.b, zero || all, zero || all);
          } else if (n.lo == 0) {
            pass(n.b, zero, all);
          }
          break;
        default:  // X: the operand one step later, never at step 0
          break;
      }
    }
    covered_.assign(size, false);
    for (NodeId id : plan_.nodes) {  // children first
      const FormulaNode& n = Node(id);
      switch (n.op) {
        case FormulaOp::kTrue:
        case FormulaOp::kFalse:
          covered_[id] = true;
          break;
        case FormulaOp::kAtom:
          covered_[id] = always[id];
          if (always[id]) flagged_atoms_.push_back(n.a);
          break;
        default:
          covered_[id] = covered_[n.a] && (!IsBinary(n.op) || covered_[n.b]);
          break;
      }
    }
  }

  // ---- scalar code (shared by both kernel shapes) ---------------------------------------

  std::string Operand(NodeId id) const { return ScalarOperandCpp(model_.arith, id); }

  // The expression of scalar node `id` (derivative.h spells them for both emitters). Square
  // roots come from detail::lane_sqrt in the batch kernels and detail::scalar_sqrt elsewhere
  // (both the same bits as std::sqrt; clang's single kernels were up to 1.9x slower with
  // std::sqrt's errno branch, docs/benchmarks.md).
  std::string ScalarExpr(NodeId id) const {
    const ScalarNode& n = model_.arith.node(id);
    if (lane_sqrt_ && n.op == ScalarOp::kSqrt) return "detail::lane_sqrt(" + Operand(n.a) + ")";
    return ScalarExprCpp(model_.arith, id);
  }

  // The atoms at the state row `s`: `const double pK = margin / scale;`.
  void EmitAtoms() {
    for (NodeId id : plan_.scalars) {
      if (model_.arith.node(id).op == ScalarOp::kState) continue;
      code_.Linef("const double a{} = {};", id, ScalarExpr(id));
    }
    EmitAtomScaling();
  }

  void EmitAtomScaling() {
    for (NodeId j : plan_.atoms) {
      const Atom& atom = model_.atoms[j];
      std::string margin = Operand(atom.margin);
      if (atom.scale == 1) {
        code_.Linef("const double p{} = {};", j, margin);
      } else {
        code_.Linef("const double p{} = {} * {};  // {} / {}", j, margin, CppDouble(1 / atom.scale),
                    margin, CppDouble(atom.scale));
      }
    }
  }

  // ---- the batch kernel's square roots --------------------------------------------------

  // The batch step in three parts, so that its square roots run on whole vectors of lanes
  // (detail::sqrt_lanes) even where std::sqrt does not vectorize: a lane loop with the
  // arithmetic before any square root, which leaves each root's argument (and every value
  // needed later) in an array of lanes; the roots, in place; a lane loop with the rest.
  // Possible when no square root depends on another one.
  struct SqrtSplit {
    std::vector<NodeId> roots;        // sqrt nodes, children first
    std::vector<bool> after;          // by scalar id: depends on a root (the second loop)
    std::vector<NodeId> carried;      // computed before the roots, used after them
    bool reads_state_before = false;  // the first loop reads the state row
    bool reads_state_after = false;   // the second loop does
  };

  bool PlanSqrtSplit(SqrtSplit* split) const {
    const auto& snodes = model_.arith.nodes();
    split->after.assign(snodes.size(), false);
    std::vector<bool> used_after(snodes.size(), false);
    auto child_ids = [&](NodeId id) {
      std::vector<NodeId> c;
      const int arity = Arity(snodes[id].op);
      if (arity > 0) c.push_back(snodes[id].a);
      if (arity > 1) c.push_back(snodes[id].b);
      return c;
    };
    for (NodeId id : plan_.scalars) {  // children first
      const ScalarNode& n = snodes[id];
      bool depends = false;
      for (NodeId c : child_ids(id)) depends = depends || split->after[c];
      if (n.op == ScalarOp::kSqrt) {
        if (depends) return false;  // a root of a root: no split
        split->roots.push_back(id);
        split->after[id] = true;
        if (snodes[n.a].op == ScalarOp::kState) split->reads_state_before = true;
        continue;
      }
      split->after[id] = depends;
      for (NodeId c : child_ids(id)) {
        const bool state = snodes[c].op == ScalarOp::kState;
        if (depends) {
          if (state) split->reads_state_after = true;
          used_after[c] = true;
        } else if (state) {
          split->reads_state_before = true;
        }
      }
    }
    if (split->roots.empty()) return false;
    for (NodeId j : plan_.atoms) {
      const NodeId m = model_.atoms[j].margin;
      used_after[m] = true;
      if (snodes[m].op == ScalarOp::kState) split->reads_state_after = true;
    }
    for (NodeId id : plan_.scalars) {
      if (used_after[id] && !split->after[id] && snodes[id].op != ScalarOp::kState) {
        split->carried.push_back(id);
      }
    }
    return true;
  }

  // The first lane loop and the roots (inside the time loop of the batch kernel).
  void EmitBeforeRoots(const SqrtSplit& split) {
    for (NodeId id : split.carried) code_.Linef("double w{}[{}];", id, kLanes);
    for (NodeId id : split.roots) code_.Linef("double w{}[{}];", id, kLanes);
    code_.Open(fmt::format("for (std::size_t l = 0; l < {}; ++l) {{", kLanes));
    if (split.reads_state_before) {
      code_.Line("const double* const s = states + l * stride + i * state_dim;");
    }
    for (NodeId id : plan_.scalars) {
      const ScalarOp op = model_.arith.node(id).op;
      if (split.after[id] || op == ScalarOp::kState) continue;
      code_.Linef("const double a{} = {};", id, ScalarExpr(id));
    }
    for (NodeId id : split.carried) code_.Linef("w{0}[l] = a{0};", id);
    for (NodeId id : split.roots) {
      code_.Linef("w{}[l] = {};  // the argument", id, Operand(model_.arith.node(id).a));
    }
    code_.Close();
    for (NodeId id : split.roots) code_.Linef("detail::sqrt_lanes(w{});", id);
  }

  // The start of the second lane loop: the carried values and roots, the rest of the
  // arithmetic, the atoms.
  void EmitAfterRoots(const SqrtSplit& split) {
    for (NodeId id : split.carried) code_.Linef("const double a{0} = w{0}[l];", id);
    for (NodeId id : plan_.scalars) {
      if (!split.after[id]) continue;
      if (model_.arith.node(id).op == ScalarOp::kSqrt) {
        code_.Linef("const double a{0} = w{0}[l];", id);
      } else {
        code_.Linef("const double a{} = {};", id, ScalarExpr(id));
      }
    }
    EmitAtomScaling();
  }

  // ---- the linear sweep ------------------------------------------------------------------

  // The value of node `id` at the current step; `lane` indexes persistent state in batches.
  std::string Val(NodeId id, const std::string& lane) const {
    const FormulaNode& n = Node(id);
    switch (n.op) {
      case FormulaOp::kTrue:
        return Rho();
      case FormulaOp::kFalse:
        return "(-" + Rho() + ")";
      case FormulaOp::kAtom:
        return fmt::format("p{}", n.a);
      case FormulaOp::kEventually:
      case FormulaOp::kAlways:
        if (!n.bounded) return fmt::format("g{}{}", id, lane);
        return fmt::format("f{}", id);
      default:
        return fmt::format("f{}", id);
    }
  }

  bool NeedsLast() const {
    for (NodeId id : plan_.nodes) {
      const FormulaNode& n = Node(id);
      const bool select = (n.op == FormulaOp::kUntil && !n.bounded) || n.op == FormulaOp::kThen;
      if (select && !covered_[id]) return true;  // covered ones need no `last ? ... :`
    }
    return false;
  }

  bool NeedsRem() const {
    for (NodeId id : plan_.nodes) {
      const FormulaNode& n = Node(id);
      if (!n.bounded) continue;
      if (n.op == FormulaOp::kUntil) return true;
      if (!rho_inf_ && n.lo > 0) return true;
    }
    return false;
  }

  // Declarations and initial values of the sweep's persistent state.
  void EmitSweepState(bool batch, bool with_work) {
    std::string dim = batch ? fmt::format("[{}]", kLanes) : "";
    std::int64_t offset = 0;
    auto array = [&](const std::string& var, std::int64_t size, const std::string& init) {
      std::int64_t total = batch ? size * kLanes : size;
      if (with_work) {
        code_.Linef("double* const {} = work + {};", var, offset);
        offset += total;
      } else {
        code_.Linef("double {}[{}];", var, total);
      }
      code_.Linef("for (std::size_t k = 0; k < {}; ++k) {}[k] = {};", total, var, init);
    };
    for (NodeId id : plan_.nodes) {
      const FormulaNode& n = Node(id);
      switch (n.op) {
        case FormulaOp::kNext:
          Scalar(batch, fmt::format("x{}", id), "(-" + Rho() + ")");
          break;
        case FormulaOp::kEventually:
        case FormulaOp::kAlways: {
          std::string identity = n.op == FormulaOp::kEventually ? "(-detail::inf)" : "detail::inf";
          if (!n.bounded) {
            Scalar(batch, fmt::format("g{}", id), identity);
          } else if (UsesVanHerk(n)) {
            // The current block's values and the previous block's suffix reductions (see
            // EmitStep), the block's running reduction, and for l > 0 a ring of the last l + 1
            // window values.
            array(fmt::format("b{}", id), n.hi - n.lo + 2, identity);
            Scalar(batch, fmt::format("run{}", id), identity);
            if (n.lo > 0) array(fmt::format("d{}", id), n.lo + 1, identity);
          } else {
            array(fmt::format("b{}", id), n.hi + 1, identity);
          }
          break;
        }
        case FormulaOp::kUntil:
          if (!n.bounded) {
            Scalar(batch, fmt::format("u{}", id), "(-detail::inf)");
          } else {
            array(fmt::format("b{}", id), n.hi + 1, "detail::inf");
            array(fmt::format("c{}", id), n.hi + 1, "(-detail::inf)");
          }
          break;
        case FormulaOp::kThen:
          Scalar(batch, fmt::format("m{}", id), "(-detail::inf)");
          Scalar(batch, fmt::format("v{}", id), "(-detail::inf)");
          break;
        default:
          break;
      }
    }
    (void)dim;
    code_.Linef("double result{} = {};", batch ? fmt::format("[{}]", kLanes) : "",
                batch ? "{}" : "0");
    if (!flagged_atoms_.empty()) {
      // A double, not a bool: lanes of one width are what lets the batch loop vectorize.
      code_.Linef("double nan_seen{} = {};  // 1 after a NaN in an atom consumed at every step",
                  batch ? fmt::format("[{}]", kLanes) : "", batch ? "{}" : "0");
    }
  }

  void Scalar(bool batch, const std::string& var, const std::string& init) {
    if (batch) {
      code_.Linef("double {}[{}];", var, kLanes);
      code_.Linef("for (std::size_t k = 0; k < {}; ++k) {}[k] = {};", kLanes, var, init);
    } else {
      code_.Linef("double {} = {};", var, init);
    }
  }

  // One step of the sweep at row `s` (the time index is `i`).
  void EmitStep(bool batch, const SqrtSplit* split = nullptr) {
    std::string lane = batch ? "[l]" : "";
    auto idx = [&](const std::string& k) {
      return batch ? fmt::format("({}) * {} + l", k, kLanes) : k;
    };
    if (NeedsLast()) code_.Line("const bool last = i + 1 == n;");
    if (NeedsRem()) code_.Line("const std::size_t rem = n - 1 - i;  // steps after this one");
    if (split != nullptr) {
      EmitAfterRoots(*split);
    } else {
      lane_sqrt_ = batch;
      EmitAtoms();
      lane_sqrt_ = false;
    }
    if (!flagged_atoms_.empty()) {
      // `|`, not `||`: no branches. std::isunordered tests two values with one compare
      // instruction (vcmpunordpd), where `p != p` needs one per value. The first term is an
      // int so that clang's -Wbitwise-instead-of-logical does not object to bool | bool.
      std::string any;
      for (std::size_t k = 0; k < flagged_atoms_.size(); k += 2) {
        if (!any.empty()) any += " | ";
        const NodeId p = flagged_atoms_[k];
        if (k + 1 < flagged_atoms_.size()) {
          const std::string pair =
              fmt::format("std::isunordered(p{}, p{})", p, flagged_atoms_[k + 1]);
          any += k == 0 ? "static_cast<int>(" + pair + ")" : pair;
        } else {
          any += fmt::format("(p{} != p{})", p, p);
        }
      }
      code_.Linef("nan_seen{0} = ({1}) ? 1.0 : nan_seen{0};", lane, any);
    }
    for (NodeId id : plan_.nodes) {
      const FormulaNode& n = Node(id);
      const std::size_t node_start = code_.size();
      std::string a =
          (n.op == FormulaOp::kTrue || n.op == FormulaOp::kFalse || n.op == FormulaOp::kAtom)
              ? ""
              : Val(n.a, lane);
      std::string b = IsBinary(n.op) ? Val(n.b, lane) : "";
      switch (n.op) {
        case FormulaOp::kTrue:
        case FormulaOp::kFalse:
        case FormulaOp::kAtom:
          break;
        case FormulaOp::kNot:
          code_.Linef("const double f{} = -{};", id, a);
          break;
        case FormulaOp::kAnd:
          code_.Linef("const double f{} = detail::min({}, {});", id, a, b);
          break;
        case FormulaOp::kOr:
          code_.Linef("const double f{} = detail::max({}, {});", id, a, b);
          break;
        case FormulaOp::kImplies:
          code_.Linef("const double f{} = detail::max(-{}, {});", id, a, b);
          break;
        case FormulaOp::kNext:
          code_.Linef("const double f{} = x{}{};  // the operand one step later", id, id, lane);
          break;
        case FormulaOp::kEventually:
        case FormulaOp::kAlways: {
          const char* op = n.op == FormulaOp::kEventually ? "max" : "min";
          if (!n.bounded) {
            code_.Linef("g{0}{1} = detail::{2}({3}, g{0}{1});", id, lane, op, a);
            break;
          }
          if (UsesVanHerk(n)) {
            EmitVanHerkStep(id, n, a, lane, idx);
            break;
          }
          EmitShift(fmt::format("b{}", id), n.hi, a, idx);
          code_.Linef("double r{} = b{}[{}];", id, id, idx(std::to_string(n.lo)));
          if (n.hi > n.lo) {
            code_.Linef("for (std::size_t k = {}; k <= {}; ++k) r{} = detail::{}(r{}, b{}[{}]);",
                        n.lo + 1, n.hi, id, op, id, id, idx("k"));
          }
          if (!rho_inf_ && n.lo > 0) {
            code_.Linef("const double f{0} = rem < {1} ? {2}{3} : r{0};  // empty window", id, n.lo,
                        n.op == FormulaOp::kEventually ? "-" : "", Rho());
          } else {
            code_.Linef("const double f{0} = r{0};", id);
          }
          break;
        }
        case FormulaOp::kUntil:
          if (!n.bounded) {
            // v = max over t' > i of min(q_t', p_i .. p_{t'-1});  u = max(q_i, v).
            // At the last step u is still its initial -inf, so min(p, u) is -inf already
            // unless p is NaN, which only matters when p is not NaN-covered.
            if (covered_[id]) {
              code_.Linef("const double v{0} = detail::min({1}, u{0}{2});", id, a, lane);
            } else {
              code_.Linef("const double v{0} = last ? -detail::inf : detail::min({1}, u{0}{2});",
                          id, a, lane);
            }
            code_.Linef("u{0}{1} = detail::max({2}, v{0});", id, lane, b);
            if (rho_inf_) {
              code_.Linef("const double f{0} = u{0}{1};", id, lane);
            } else {
              code_.Linef("const double f{0} = detail::max(detail::min({1}, {2}), v{0});", id, b,
                          Rho());
            }
          } else {
            EmitShift(fmt::format("b{}", id), n.hi, a, idx);
            EmitShift(fmt::format("c{}", id), n.hi, b, idx);
            // run: min of p over [i, i + k), +rho_max while empty.
            code_.Linef("double run{} = {};", id, Rho());
            if (n.lo > 0) {
              code_.Linef(
                  "for (std::size_t k = 0; k < {0}; ++k) run{1} = k == 0 ? b{1}[{2}] : "
                  "detail::min(run{1}, b{1}[{2}]);",
                  n.lo, id, idx("k"));
            }
            code_.Linef("double r{} = -detail::inf;", id);
            code_.Open(fmt::format("for (std::size_t k = {}; k <= {}; ++k) {{", n.lo, n.hi));
            code_.Linef("const double term = detail::min(c{}[{}], run{});", id, idx("k"), id);
            code_.Linef("r{0} = detail::max(r{0}, k <= rem ? term : -detail::inf);", id);
            code_.Linef("run{0} = k == 0 ? b{0}[{1}] : detail::min(run{0}, b{0}[{1}]);", id,
                        idx("k"));
            code_.Close();
            if (!rho_inf_ && n.lo > 0) {
              code_.Linef("const double f{0} = rem < {1} ? -{2} : r{0};  // empty window", id, n.lo,
                          Rho());
            } else {
              code_.Linef("const double f{0} = r{0};", id);
            }
          }
          break;
        case FormulaOp::kThen:
          // v = max over t' > i of min(q_t', max of p over [i, t'));  m = max of q over [i, n).
          if (covered_[id]) {  // m and v are still -inf at the last step (see U)
            code_.Linef("v{0}{1} = detail::max(detail::min({2}, m{0}{1}), v{0}{1});", id, lane, a);
          } else {
            code_.Linef(
                "v{0}{1} = last ? -detail::inf : detail::max(detail::min({2}, m{0}{1}), v{0}{1});",
                id, lane, a);
          }
          code_.Linef("m{0}{1} = detail::max({2}, m{0}{1});", id, lane, b);
          // The term t' = i is min(q_i, -rho_max): -rho_max, or NaN when q_i is NaN. With
          // rho_max infinite and q_i's NaN in the flag, it never changes the max.
          if (covered_[id] && rho_inf_) {
            code_.Linef("const double f{0} = v{0}{1};", id, lane);
          } else {
            code_.Linef("const double f{0} = detail::max(detail::min({1}, -{2}), v{0}{3});", id, b,
                        Rho(), lane);
          }
          break;
      }
      if (covered_[id]) {  // see PlanNanFlag
        code_.ReplaceSince(node_start, "detail::min(", "detail::min_fast(");
        code_.ReplaceSince(node_start, "detail::max(", "detail::max_fast(");
      }
    }
    // X nodes remember their operand for the step before.
    for (NodeId id : plan_.nodes) {
      const FormulaNode& n = Node(id);
      if (n.op == FormulaOp::kNext) code_.Linef("x{}{} = {};", id, lane, Val(n.a, lane));
    }
    code_.Linef("result{} = {};", lane, Val(plan_.root, lane));
    if (!batch) EmitVanHerkBlockEnds(false);  // the batch kernel does it after its lane loop
  }

  // One step of a van Herk/Gil-Werman window reduction of F[l,h] / G[l,h] (width W = h-l+1).
  // Steps are cut into blocks of W in sweep order; pos is the step's position in its block.
  // b[0..pos] holds the block's values so far (run is their reduction) and b[pos+1..W-1] the
  // previous block's suffix reductions, i.e. exactly its times still in the window; b[W] is
  // the identity. So the reduction over [i, i+W-1] (truncated at n-1) is op(run, b[pos+1]),
  // and F[l,h] at step i is that value at step i + l, which a ring of l + 1 values delays.
  template <typename Idx>
  void EmitVanHerkStep(NodeId id, const FormulaNode& n, const std::string& a,
                       const std::string& lane, Idx idx) {
    const char* op = n.op == FormulaOp::kEventually ? "max" : "min";
    const std::int64_t width = n.hi - n.lo + 1;
    code_.Linef("const std::size_t pos{} = (n - 1 - i) % {};  // position in the block", id, width);
    code_.Linef("b{}[{}] = {};", id, idx(fmt::format("pos{}", id)), a);
    code_.Linef("run{0}{1} = pos{0} == 0 ? {2} : detail::{3}({2}, run{0}{1});", id, lane, a, op);
    code_.Linef("const double w{0} = detail::{1}(run{0}{2}, b{0}[{3}]);", id, op, lane,
                idx(fmt::format("pos{} + 1", id)));
    std::string value = fmt::format("w{}", id);
    if (n.lo > 0) {
      const std::int64_t ring = n.lo + 1;
      code_.Linef("d{}[{}] = w{};", id, idx(fmt::format("(n - 1 - i) % {}", ring)), id);
      value = fmt::format("d{}[{}]", id, idx(fmt::format("(n - i) % {}", ring)));  // l steps ago
    }
    if (!rho_inf_ && n.lo > 0) {
      code_.Linef("const double f{0} = rem < {1} ? {2}{3} : {4};  // empty window", id, n.lo,
                  n.op == FormulaOp::kEventually ? "-" : "", Rho(), value);
    } else {
      code_.Linef("const double f{} = {};", id, value);
    }
    van_herk_.push_back(id);
  }

  // At the end of a block the values become suffix reductions, for the next block.
  void EmitVanHerkBlockEnds(bool batch) {
    for (NodeId id : van_herk_) {
      const FormulaNode& n = Node(id);
      const std::int64_t width = n.hi - n.lo + 1;
      const char* op = n.op == FormulaOp::kEventually ? "max" : "min";
      const char* form = covered_[id] ? "_fast" : "";
      code_.Open(fmt::format("if ((n - 1 - i) % {} == {}) {{  // the block is complete", width,
                             width - 1));
      if (batch) {
        code_.Open(fmt::format("for (std::size_t k = {}; k-- > 0;) {{", width - 1));
        code_.Linef(
            "for (std::size_t l = 0; l < {0}; ++l) b{1}[k * {0} + l] = detail::{2}{3}(b{1}[(k + 1) "
            "* {0} + l], b{1}[k * {0} + l]);",
            kLanes, id, op, form);
        code_.Close();
      } else {
        code_.Linef(
            "for (std::size_t k = {0}; k-- > 0;) b{1}[k] = detail::{2}{3}(b{1}[k + 1], b{1}[k]);",
            width - 1, id, op, form);
      }
      code_.Close();
    }
    van_herk_.clear();
  }

  // Shifts a window buffer one step (position k holds time i + k) and stores `value` at 0.
  template <typename Idx>
  void EmitShift(const std::string& buf, std::int64_t hi, const std::string& value, Idx idx) {
    if (hi > 0) {
      code_.Linef("for (std::size_t k = {}; k > 0; --k) {}[{}] = {}[{}];", hi, buf, idx("k"), buf,
                  idx("k - 1"));
    }
    code_.Linef("{}[{}] = {};", buf, idx("0"), value);
  }

  void EmitRowPointer() {
    if (plan_.reads_state) code_.Line("const double* const s = row;");
  }

  void EmitLinearSingle(bool with_work) {
    const std::string& name = def_.name;
    code_.Linef("/// rho({}, 0, n-1) of the trajectory `states` (n rows of state_dim, row-major);",
                name);
    code_.Line("/// NaN when n == 0 or when a state the formula reads is NaN.");
    if (with_work) {
      code_.Linef(
          "inline double {}(const double* states, std::size_t n, "
          "double* work) noexcept {{",
          name);
    } else {
      code_.Linef(
          "inline double {}(const double* states, std::size_t n) "
          "noexcept {{",
          name);
    }
    code_.Open("  if (n == 0) return std::numeric_limits<double>::quiet_NaN();");
    EmitSweepState(false, with_work);
    code_.Open("for (std::size_t i = n; i-- > 0;) {");
    if (plan_.reads_state) {
      code_.Line("const double* const s = states + i * state_dim;");
    }
    EmitStep(false);
    code_.Close();
    if (!plan_.reads_state) code_.Line("static_cast<void>(states);");
    if (flagged_atoms_.empty()) {
      code_.Line("return result;");
    } else {
      code_.Line("return nan_seen != 0 ? std::numeric_limits<double>::quiet_NaN() : result;");
    }
    code_.Close();
  }

  void EmitLinearBatch() {
    const std::string& name = def_.name;
    EmitLanes();
    code_.Line("");
    code_.Linef("/// `count` trajectories of n rows each, back to back: out[j] = {}(trajectory j).",
                name);
    code_.Linef("/// Runs {} trajectories per sweep, one per lane, so the compiler can vectorize.",
                kLanes);
    code_.Linef(
        "inline void {}_batch(const double* states, std::size_t n, "
        "std::size_t count, double* out) noexcept {{",
        name);
    code_.Open("  const std::size_t stride = n * state_dim;");
    // (A remainder loop that starts where the full groups end keeps GCC's
    // -Waggressive-loop-optimizations quiet when n and count are constants.)
    code_.Linef("const std::size_t full = n > 0 ? count - count % {} : 0;", kLanes);
    code_.Linef(
        "for (std::size_t j = 0; j < full; j += {}) detail::{}_lanes(states + j * stride, n, "
        "stride, out + j);",
        kLanes, name);
    code_.Linef("for (std::size_t j = full; j < count; ++j) out[j] = {}(states + j * stride, n);",
                Q(name));
    code_.Close();
  }

  // detail::NAME_lanes: one sweep of the batch kernel over kLanes trajectories. It is kept
  // out of line: inlined into its caller (or cloned for a constant n), GCC 12 also stores
  // every lane array to the stack at every step (dead stores it does not remove), which makes
  // the loop 1.1 to 3.7x slower depending on where the stack lies (docs/codegen.md, "The
  // batch kernel"). `noipa` (GCC 8 and later) stops both the inlining and the cloning.
  void EmitLanes() {
    const std::string& name = def_.name;
    code_.Line("namespace detail {");
    code_.Linef(
        "/// One sweep of `{}_batch`: {} trajectories `stride` doubles apart, one per lane.", name,
        kLanes);
    code_.Line("#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 8");
    code_.Line("__attribute__((noipa))");
    code_.Line("#elif defined(__GNUC__)");
    code_.Line("__attribute__((noinline))");
    code_.Line("#endif");
    code_.Open(
        fmt::format("inline void {}_lanes(const double* states, std::size_t n, std::size_t stride, "
                    "double* out) noexcept {{",
                    name));
    EmitSweepState(true, false);
    code_.Open("for (std::size_t i = n; i-- > 0;) {");
    SqrtSplit split;
    const bool split_roots = PlanSqrtSplit(&split);
    if (split_roots) EmitBeforeRoots(split);
    code_.Open(fmt::format("for (std::size_t l = 0; l < {}; ++l) {{", kLanes));
    if (split_roots ? split.reads_state_after : plan_.reads_state) {
      code_.Line("const double* const s = states + l * stride + i * state_dim;");
    }
    EmitStep(true, split_roots ? &split : nullptr);
    code_.Close();
    EmitVanHerkBlockEnds(true);
    code_.Close();
    if (flagged_atoms_.empty()) {
      code_.Linef("for (std::size_t l = 0; l < {}; ++l) out[l] = result[l];", kLanes);
    } else {
      code_.Linef(
          "for (std::size_t l = 0; l < {}; ++l) "
          "out[l] = nan_seen[l] != 0 ? std::numeric_limits<double>::quiet_NaN() : result[l];",
          kLanes);
    }
    if (!plan_.reads_state) code_.Line("static_cast<void>(stride);");
    code_.Close();
    code_.Line("}  // namespace detail");
  }

  // ---- work memory and the column evaluation ----------------------------------------------

  // The work layout: named arrays of n doubles and matrices of n(n+1)/2 doubles.
  struct WorkLayout {
    std::vector<std::string> arrays;    // n doubles each
    std::vector<std::string> matrices;  // n (n + 1) / 2 doubles each
    std::int64_t fixed = 0;             // linear kernels: buffer doubles
  };

  WorkLayout Layout() const {
    WorkLayout w;
    if (linear_) {
      w.fixed = buffer_doubles_;
      return w;
    }
    for (NodeId id : plan_.nodes) {
      const FormulaNode& n = Node(id);
      if (n.op == FormulaOp::kTrue || n.op == FormulaOp::kFalse) continue;
      w.arrays.push_back(plan_.window_independent[id] ? fmt::format("t{}", id)
                                                      : fmt::format("c{}", id));
      if (NeedsMatrix(id)) w.matrices.push_back(fmt::format("m{}", id));
    }
    return w;
  }

  bool NeedsMatrix(NodeId id) const {
    const FormulaNode& n = Node(id);
    if (n.op != FormulaOp::kUntil && n.op != FormulaOp::kThen) return false;
    if (plan_.left_safe[n.a]) return false;
    return n.bounded || !plan_.window_independent[n.b];
  }

  void EmitWorkSize() {
    WorkLayout w = Layout();
    const std::string& name = def_.name;
    code_.Linef("/// Work memory (in doubles) that `{}(states, n, work)` needs for n steps.", name);
    if (linear_) {
      code_.Linef(
          "inline constexpr std::size_t {}_work_size(std::size_t) noexcept {{ return {}; }}", name,
          w.fixed);
      return;
    }
    code_.Linef("inline constexpr std::size_t {}_work_size(std::size_t n) noexcept {{", name);
    code_.Linef("  return {} * n + {} * (n * (n + 1) / 2);", w.arrays.size(), w.matrices.size());
    code_.Line("}");
  }

  // The value of node `id` at window [a, e] in the column evaluation.
  std::string CVal(NodeId id, const std::string& a) const {
    const FormulaNode& n = Node(id);
    if (n.op == FormulaOp::kTrue) return Rho();
    if (n.op == FormulaOp::kFalse) return "(-" + Rho() + ")";
    if (plan_.window_independent[id]) return fmt::format("t{}[{}]", id, a);
    return fmt::format("c{}[{}]", id, a);
  }

  void EmitQuadratic() {
    const std::string& name = def_.name;
    WorkLayout w = Layout();
    code_.Linef("/// rho({}, 0, n-1) with caller work memory of {}_work_size(n) doubles.", name,
                name);
    code_.Line("/// NaN when n == 0 or when a state the formula reads is NaN.");
    code_.Linef(
        "inline double {}(const double* states, std::size_t n, "
        "double* work) noexcept {{",
        name);
    code_.Open("  if (n == 0) return std::numeric_limits<double>::quiet_NaN();");
    for (std::size_t k = 0; k < w.arrays.size(); ++k) {
      code_.Linef("double* const {} = work + {} * n;", w.arrays[k], k);
    }
    for (std::size_t k = 0; k < w.matrices.size(); ++k) {
      code_.Linef("double* const {} = work + {} * n + {} * (n * (n + 1) / 2);", w.matrices[k],
                  w.arrays.size(), k);
    }
    // Window-independent nodes: one value per time step.
    code_.Open("for (std::size_t i = 0; i < n; ++i) {");
    if (plan_.reads_state) code_.Line("const double* const s = states + i * state_dim;");
    EmitAtoms();
    for (NodeId id : plan_.nodes) {
      if (!plan_.window_independent[id]) continue;
      const FormulaNode& n = Node(id);
      std::string a = n.op == FormulaOp::kAtom ? "" : CVal(n.a, "i");
      std::string b = IsBinary(n.op) ? CVal(n.b, "i") : "";
      switch (n.op) {
        case FormulaOp::kAtom:
          code_.Linef("t{}[i] = p{};", id, n.a);
          break;
        case FormulaOp::kNot:
          code_.Linef("t{}[i] = -{};", id, a);
          break;
        case FormulaOp::kAnd:
          code_.Linef("t{}[i] = detail::min({}, {});", id, a, b);
          break;
        case FormulaOp::kOr:
          code_.Linef("t{}[i] = detail::max({}, {});", id, a, b);
          break;
        case FormulaOp::kImplies:
          code_.Linef("t{}[i] = detail::max(-{}, {});", id, a, b);
          break;
        default:
          break;
      }
    }
    code_.Close();
    if (!plan_.reads_state) code_.Line("static_cast<void>(states);");
    // Every other node, one window end e at a time: column c[a] = rho(node, a, e), a <= e.
    code_.Open("for (std::size_t e = 0; e < n; ++e) {");
    for (NodeId id : plan_.nodes) {
      if (plan_.window_independent[id]) continue;
      EmitColumn(id);
    }
    code_.Close();
    code_.Linef("return {};", CVal(plan_.root, "0"));
    code_.Close();
  }

  void EmitColumn(NodeId id) {
    const FormulaNode& n = Node(id);
    auto va = [&](const std::string& a) { return CVal(n.a, a); };
    auto vb = [&](const std::string& a) { return CVal(n.b, a); };
    std::string c = fmt::format("c{}", id);
    code_.Linef("// node {}: {}", id, Describe(n));
    switch (n.op) {
      case FormulaOp::kNot:
        code_.Linef("for (std::size_t a = 0; a <= e; ++a) {}[a] = -{};", c, va("a"));
        break;
      case FormulaOp::kAnd:
      case FormulaOp::kOr:
        code_.Linef("for (std::size_t a = 0; a <= e; ++a) {}[a] = detail::{}({}, {});", c,
                    n.op == FormulaOp::kAnd ? "min" : "max", va("a"), vb("a"));
        break;
      case FormulaOp::kImplies:
        code_.Linef("for (std::size_t a = 0; a <= e; ++a) {}[a] = detail::max(-{}, {});", c,
                    va("a"), vb("a"));
        break;
      case FormulaOp::kNext:
        code_.Linef("for (std::size_t a = 0; a < e; ++a) {}[a] = {};", c, va("a + 1"));
        code_.Linef("{}[e] = -{};", c, Rho());
        break;
      case FormulaOp::kEventually:
      case FormulaOp::kAlways: {
        bool ev = n.op == FormulaOp::kEventually;
        const char* op = ev ? "max" : "min";
        if (!n.bounded) {
          code_.Linef("{}[e] = {};", c, va("e"));
          code_.Linef("for (std::size_t a = e; a-- > 0;) {0}[a] = detail::{1}({2}, {0}[a + 1]);", c,
                      op, va("a"));
          break;
        }
        code_.Open("for (std::size_t a = 0; a <= e; ++a) {");
        code_.Linef("const std::size_t lo = a + {};", n.lo);
        code_.Linef("const std::size_t hi = a + {0} < e ? a + {0} : e;", n.hi);
        code_.Linef("double r = {}{};", ev ? "-" : "", Rho());
        code_.Open("if (lo <= hi) {");
        code_.Linef("r = {};", va("lo"));
        code_.Linef("for (std::size_t t = lo + 1; t <= hi; ++t) r = detail::{}(r, {});", op,
                    va("t"));
        code_.Close();
        code_.Linef("{}[a] = r;", c);
        code_.Close();
        break;
      }
      case FormulaOp::kUntil:
      case FormulaOp::kThen:
        EmitUntilColumn(id);
        break;
      default:
        break;
    }
  }

  std::string Describe(const FormulaNode& n) const {
    std::string bounds = n.bounded ? fmt::format("[{},{}]", n.lo, n.hi) : "";
    switch (n.op) {
      case FormulaOp::kNot:
        return fmt::format("!n{}", n.a);
      case FormulaOp::kAnd:
        return fmt::format("n{} && n{}", n.a, n.b);
      case FormulaOp::kOr:
        return fmt::format("n{} || n{}", n.a, n.b);
      case FormulaOp::kImplies:
        return fmt::format("n{} -> n{}", n.a, n.b);
      case FormulaOp::kNext:
        return fmt::format("X n{}", n.a);
      case FormulaOp::kEventually:
        return fmt::format("F{} n{}", bounds, n.a);
      case FormulaOp::kAlways:
        return fmt::format("G{} n{}", bounds, n.a);
      case FormulaOp::kUntil:
        return fmt::format("n{} U{} n{}", n.a, bounds, n.b);
      case FormulaOp::kThen:
        return fmt::format("n{} T n{}", n.a, n.b);
      default:
        return "";
    }
  }

  void EmitUntilColumn(NodeId id) {
    const FormulaNode& n = Node(id);
    bool until = n.op == FormulaOp::kUntil;
    const char* inner = until ? "min" : "max";  // how the left operand is combined
    std::string empty_inner = until ? Rho() : "(-" + Rho() + ")";
    std::string c = fmt::format("c{}", id);
    auto va = [&](const std::string& a) { return CVal(n.a, a); };
    auto vb = [&](const std::string& a) { return CVal(n.b, a); };
    if (NeedsMatrix(id)) {
      // Row e of the matrix: P(a, e) = min (U) / max (T) of rho(p, t'', e) over t'' in [a, e).
      std::string m = fmt::format("m{}", id);
      code_.Linef("double* const row{} = {} + e * (e + 1) / 2;", id, m);
      code_.Linef("row{}[e] = {};", id, empty_inner);
      code_.Linef(
          "for (std::size_t a = e; a-- > 0;) row{0}[a] = a + 1 == e ? {1} : detail::{2}({1}, "
          "row{0}[a + 1]);",
          id, va("a"), inner);
      code_.Open("for (std::size_t a = 0; a <= e; ++a) {");
      if (n.bounded) {
        code_.Linef("const std::size_t lo = a + {};", n.lo);
        code_.Linef("const std::size_t hi = a + {0} < e ? a + {0} : e;", n.hi);
      } else {
        code_.Line("const std::size_t lo = a;");
        code_.Line("const std::size_t hi = e;");
      }
      code_.Linef("double r = -{};", Rho());
      code_.Open("if (lo <= hi) {");
      code_.Linef("r = detail::min({}, {}[lo * (lo + 1) / 2 + a]);", vb("lo"), m);
      code_.Linef(
          "for (std::size_t t = lo + 1; t <= hi; ++t) r = detail::max(r, detail::min({}, "
          "{}[t * (t + 1) / 2 + a]));",
          vb("t"), m);
      code_.Close();
      code_.Linef("{}[a] = r;", c);
      code_.Close();
      return;
    }
    if (plan_.left_safe[n.a] && !n.bounded) {
      // The left operand reads nothing past t''+1, so the sweep's recurrence holds per column.
      code_.Open("{");
      if (until) {
        code_.Line("double w = -detail::inf;");
        code_.Open("for (std::size_t a = e + 1; a-- > 0;) {");
        code_.Linef("const double v = a == e ? -detail::inf : detail::min({}, w);", va("a"));
        code_.Linef("w = detail::max({}, v);", vb("a"));
        if (rho_inf_) {
          code_.Linef("{}[a] = w;", c);
        } else {
          code_.Linef("{}[a] = detail::max(detail::min({}, {}), v);", c, vb("a"), Rho());
        }
      } else {
        code_.Line("double m = -detail::inf, v = -detail::inf;");
        code_.Open("for (std::size_t a = e + 1; a-- > 0;) {");
        code_.Linef("v = a == e ? -detail::inf : detail::max(detail::min({}, m), v);", va("a"));
        code_.Linef("m = detail::max({}, m);", vb("a"));
        code_.Linef("{}[a] = detail::max(detail::min({}, -{}), v);", c, vb("a"), Rho());
      }
      code_.Close();
      code_.Close();
      return;
    }
    if (plan_.left_safe[n.a]) {
      // Bounded U with a left operand read at single steps: a running min per start a.
      code_.Open("for (std::size_t a = 0; a <= e; ++a) {");
      code_.Linef("const std::size_t lo = a + {};", n.lo);
      code_.Linef("const std::size_t hi = a + {0} < e ? a + {0} : e;", n.hi);
      code_.Linef("double r = -{};", Rho());
      code_.Open("if (lo <= hi) {");
      code_.Linef("double run = {};", Rho());
      code_.Linef(
          "for (std::size_t t = a; t < lo; ++t) run = t == a ? {0} : detail::min(run, {0});",
          va("t"));
      code_.Line("r = -detail::inf;");
      code_.Open("for (std::size_t t = lo; t <= hi; ++t) {");
      code_.Linef("r = detail::max(r, detail::min({}, run));", vb("t"));
      code_.Linef("run = t == a ? {0} : detail::min(run, {0});", va("t"));
      code_.Close();
      code_.Close();
      code_.Linef("{}[a] = r;", c);
      code_.Close();
      return;
    }
    // A temporal left operand with a window-independent right operand: the value for window
    // end e extends the one for e - 1 by the term t' = e (c keeps it between columns).
    code_.Open("{");
    code_.Linef("const double qe = {};", vb("e"));
    code_.Linef("{}[e] = detail::min(qe, {});", c, until ? Rho() : "-" + Rho());
    code_.Line("double run = 0;");
    code_.Open("for (std::size_t a = e; a-- > 0;) {");
    code_.Linef("run = a + 1 == e ? {0} : detail::{1}({0}, run);", va("a"), inner);
    code_.Linef("{0}[a] = detail::max({0}[a], detail::min(qe, run));", c);
    code_.Close();
    code_.Close();
  }

  void EmitAllocatingWrappers() {
    const std::string& name = def_.name;
    code_.Linef("/// rho({}, 0, n-1), allocating the work memory (NaN if that fails).", name);
    code_.Open(
        fmt::format("inline double {}(const double* states, std::size_t n) noexcept {{", name));
    code_.Open("try {");
    code_.Linef("std::vector<double> work({}_work_size(n) + 1);", Q(name));
    code_.Linef("return {}(states, n, work.data());", Q(name));
    code_.Middle("} catch (...) {");
    code_.Line("return std::numeric_limits<double>::quiet_NaN();");
    code_.Close();
    code_.Close();
    code_.Line("");
    code_.Linef("/// `count` trajectories of n rows each, back to back: out[j] = {}(trajectory j).",
                name);
    code_.Open(
        fmt::format("inline void {}_batch(const double* states, std::size_t n, "
                    "std::size_t count, double* out) noexcept {{",
                    name));
    code_.Open("try {");
    code_.Linef("std::vector<double> work({}_work_size(n) + 1);", Q(name));
    code_.Open("for (std::size_t j = 0; j < count; ++j) {");
    code_.Linef("out[j] = n == 0 ? std::numeric_limits<double>::quiet_NaN()");
    code_.Linef("             : {}(states + j * n * state_dim, n, work.data());", Q(name));
    code_.Close();
    code_.Middle("} catch (...) {");
    code_.Line(
        "for (std::size_t j = 0; j < count; ++j) out[j] = "
        "std::numeric_limits<double>::quiet_NaN();");
    code_.Close();
    code_.Close();
  }

  std::string Q(const std::string& name) const { return "::" + ns_ + "::" + name; }

  void EmitSpecType() {
    std::string q = Q(def_.name);
    code_.Linef("/// `{}` as a type, for templates that take a spec as a parameter.", def_.name);
    code_.Open(fmt::format("struct {}_spec {{", def_.name));
    code_.Linef("static constexpr std::size_t state_dim = ::{}::state_dim;", ns_);
    code_.Linef("static constexpr const char* name = \"{}\";", def_.name);
    code_.Linef("static constexpr const char* source = \"{}\";", CppStringBody(def_.text));
    code_.Linef("static constexpr bool linear_time = {};", linear_ ? "true" : "false");
    code_.Line("static double robustness(const double* states, std::size_t n) noexcept {");
    code_.Linef("  return {}(states, n);", q);
    code_.Line("}");
    code_.Line("static void batch(const double* states, std::size_t n, std::size_t count,");
    code_.Line("                  double* out) noexcept {");
    code_.Linef("  {}_batch(states, n, count, out);", q);
    code_.Line("}");
    code_.Linef(
        "static std::size_t work_size(std::size_t n) noexcept {{ return {}_work_size(n); }}", q);
    code_.Line(
        "static double robustness(const double* states, std::size_t n, double* work) noexcept {");
    code_.Linef("  return {}(states, n, work);", q);
    code_.Line("}");
    // Gradient and smooth kernels (codegen_grad.cc, issue 6).
    for (const std::string& line : GradSpecLines(def_, ns_)) code_.Line(line);
    code_.Close("};");
  }

 public:
  std::string ns_;

 private:
  const Model& model_;
  const FormulaDef& def_;
  KernelPlan plan_;
  Code& code_;
  bool rho_inf_ = true;
  bool linear_ = true;
  bool stack_buffers_ = true;
  std::int64_t buffer_doubles_ = 0;
  bool lane_sqrt_ = false;             // sqrt as detail::lane_sqrt (the batch kernels)
  std::vector<NodeId> van_herk_;       // van Herk windows of the step being emitted
  std::vector<bool> covered_;          // by formula node id: NaN-covered (PlanNanFlag)
  std::vector<NodeId> flagged_atoms_;  // atom indices checked into the NaN flag
};

std::string Guard(const std::string& ns) {
  std::string g = "TLTL_GENERATED_";
  for (char ch : ns) {
    unsigned char u = static_cast<unsigned char>(ch);
    char c = std::isalnum(u) ? static_cast<char>(std::toupper(u)) : '_';
    if (c != '_' || g.back() != '_') g += c;  // no `__`: such names are reserved
  }
  return g + "_HPP_";
}

// The header's square roots: detail::scalar_sqrt for the single kernels (the sqrtsd builtin,
// without std::sqrt's errno check) and detail::lane_sqrt / sqrt_lanes for the batch kernels.
// detail::lane_sqrt, the square root of the batch kernels: std::sqrt may set errno, and then
// neither GCC nor clang vectorizes it unless the includer passes -fno-math-errno. With FMA
// hardware (whatever -fno-math-errno says, so that every translation unit of a program sees
// the same definition) the header therefore computes the correctly rounded square root (the
// same bits as std::sqrt, see docs/codegen.md) from operations that always vectorize: an initial
// reciprocal square root from the exponent bits, three Newton steps, one FMA-based
// correction, and Tuckerman's rounding test, which picks among y - ulp, y and y + ulp.
void EmitSqrtHelpers(Code& code) {
  static constexpr std::string_view kLines[] = {
      "// The square root of the batch kernels: bit-identical to std::sqrt, and vectorizable",
      "// whatever the math flags (std::sqrt may set errno, which stops vectorization). Without",
      "// FMA hardware it is std::sqrt.",
      "#if !(defined(__FMA__) || defined(__FP_FAST_FMA))",
      "inline double lane_sqrt(double x) noexcept { return std::sqrt(x); }",
      "#else",
      "inline double bits_to_double(std::uint64_t b) noexcept {",
      "  double d;",
      "  std::memcpy(&d, &b, sizeof d);",
      "  return d;",
      "}",
      "inline std::uint64_t double_to_bits(double d) noexcept {",
      "  std::uint64_t b;",
      "  std::memcpy(&b, &d, sizeof b);",
      "  return b;",
      "}",
      "inline double lane_sqrt(double x) noexcept {",
      "  const bool tiny = x < 0x1p-900;  // scaled by 2^600 so no step underflows",
      "  const double xs = tiny ? x * 0x1p600 : x;",
      "  double r = bits_to_double(0x5FE6EB50C7B537A9u - (double_to_bits(xs) >> 1));",
      "  const double h = 0.5 * xs;",
      "  r = r * (1.5 - h * r * r);  // 1/sqrt(xs) to about 2e-3, 5e-6, 4e-11 relative",
      "  r = r * (1.5 - h * r * r);",
      "  r = r * (1.5 - h * r * r);",
      "  double y = xs * r;",
      "  y = std::fma(std::fma(-y, y, xs), 0.5 * r, y);  // within one ulp of sqrt(xs)",
      "  const double e = std::fma(-y, y, xs);          // xs - y*y, exact",
      "  const double binade = bits_to_double(double_to_bits(y) & 0x7FF0000000000000u);",
      "  const double up = binade * 0x1p-52;                 // the spacing above y",
      "  const double down = y == binade ? 0.5 * up : up;    // and below it",
      "  y = e > y * up ? y + up : (e <= -(y * down) ? y - down : y);  // round to nearest",
      "  y = tiny ? y * 0x1p-300 : y;",
      "  y = x == 0 || x == inf ? x : y;  // sqrt(+-0) = +-0, sqrt(inf) = inf",
      "  return x < 0 ? std::numeric_limits<double>::quiet_NaN() : y;  // NaN stays NaN",
      "}",
      "#endif",
      "// The square roots of 8 lanes, in place: the vector sqrt instruction where the",
      "// compiler has it as a builtin (the same correctly rounded result), else lane_sqrt.",
      "inline void sqrt_lanes_portable(double* v) noexcept {",
      "  for (std::size_t k = 0; k < 8; ++k) v[k] = lane_sqrt(v[k]);",
      "}",
      "#if defined(__has_builtin) && (defined(__x86_64__) || defined(__i386__))",
      "#if defined(__AVX512F__) && __has_builtin(__builtin_ia32_sqrtpd512)",
      "inline void sqrt_lanes(double* v) noexcept {",
      "  typedef double v8 __attribute__((vector_size(64)));",
      "  v8 x;",
      "  std::memcpy(&x, v, sizeof x);",
      "#if defined(__clang__)",
      "  x = __builtin_ia32_sqrtpd512(x, 4);  // 4: in the current rounding mode",
      "#else",
      "  x = __builtin_ia32_sqrtpd512(x);",
      "#endif",
      "  std::memcpy(v, &x, sizeof x);",
      "}",
      "#elif defined(__AVX__) && __has_builtin(__builtin_ia32_sqrtpd256)",
      "inline void sqrt_lanes(double* v) noexcept {",
      "  typedef double v4 __attribute__((vector_size(32)));",
      "  for (std::size_t k = 0; k < 8; k += 4) {",
      "    v4 x;",
      "    std::memcpy(&x, v + k, sizeof x);",
      "    x = __builtin_ia32_sqrtpd256(x);",
      "    std::memcpy(v + k, &x, sizeof x);",
      "  }",
      "}",
      "#elif defined(__SSE2__) && __has_builtin(__builtin_ia32_sqrtpd)",
      "inline void sqrt_lanes(double* v) noexcept {",
      "  typedef double v2 __attribute__((vector_size(16)));",
      "  for (std::size_t k = 0; k < 8; k += 2) {",
      "    v2 x;",
      "    std::memcpy(&x, v + k, sizeof x);",
      "    x = __builtin_ia32_sqrtpd(x);",
      "    std::memcpy(v + k, &x, sizeof x);",
      "  }",
      "}",
      "#else",
      "inline void sqrt_lanes(double* v) noexcept { sqrt_lanes_portable(v); }",
      "#endif",
      "#else",
      "inline void sqrt_lanes(double* v) noexcept { sqrt_lanes_portable(v); }",
      "#endif",
      "// The square root of the single kernels: the scalar sqrt instruction through the",
      "// compiler's builtin where it has one (the same correctly rounded result as std::sqrt,",
      "// without std::sqrt's errno branch), else std::sqrt.",
      "#if defined(__has_builtin) && (defined(__x86_64__) || defined(__i386__)) && "
      "defined(__SSE2__)",
      "#if __has_builtin(__builtin_ia32_sqrtsd)",
      "inline double scalar_sqrt(double x) noexcept {",
      "  typedef double v2 __attribute__((vector_size(16)));",
      "  const v2 v = {x, 0.0};",
      "  return __builtin_ia32_sqrtsd(v)[0];",
      "}",
      "#else",
      "inline double scalar_sqrt(double x) noexcept { return std::sqrt(x); }",
      "#endif",
      "#else",
      "inline double scalar_sqrt(double x) noexcept { return std::sqrt(x); }",
      "#endif",
  };
  for (std::string_view line : kLines) code.Line(line);
}

}  // namespace

std::string EmitHeader(const Model& model, const EmitOptions& options) {
  std::string ns = options.ns.empty() ? model.name : options.ns;
  Code code;
  code.Linef("// Generated by tltlc from {}. Do not edit: change the spec and regenerate.",
             options.source_name);
  code.Line("//");
  code.Line("// Spec source:");
  std::string_view text = options.source_text;
  while (!text.empty()) {
    std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    std::string copy(line);
    while (!copy.empty() && (copy.back() == '\r' || copy.back() == ' ' || copy.back() == '\t')) {
      copy.pop_back();
    }
    // A trailing backslash would continue the comment onto the next line.
    if (!copy.empty() && copy.back() == '\\') copy += " (backslash)";
    code.Line(copy.empty() ? "//" : "//   " + copy);
  }
  code.Line("//");
  code.Line("// Kernels: for each formula, per time step of the linear sweep:");
  // One planned emitter per formula, for the banner now and the kernels below (an emitter
  // writes nothing until Emit()).
  std::vector<KernelEmitter> emitters;
  emitters.reserve(model.outputs.size());
  for (const FormulaDef& def : model.outputs) {
    KernelEmitter& emitter = emitters.emplace_back(model, def, code);
    emitter.ns_ = ns;
    code.Linef("//   {}: {}", def.name, DescribeClass(emitter.plan().kind));
    code.Linef("//     {}", emitter.CostLine());
  }
  std::string guard = Guard(ns);
  code.Linef("#ifndef {}", guard);
  code.Linef("#define {}", guard);
  code.Line("");
  bool uses_sqrt = false;
  for (const ScalarNode& n : model.arith.nodes()) uses_sqrt = uses_sqrt || n.op == ScalarOp::kSqrt;
  code.Line("#include <cmath>");
  code.Line("#include <cstddef>");
  if (uses_sqrt) {
    code.Line("#include <cstdint>");
    code.Line("#include <cstring>");
  }
  code.Line("#include <limits>");
  code.Line("#include <vector>");
  code.Line("");
  code.Linef("namespace {} {{", ns);
  code.Line("");
  code.Linef("/// Doubles per state row: the fields below, in order.");
  code.Linef("inline constexpr std::size_t state_dim = {};", model.state_dim);
  code.Line("");
  code.Line("namespace detail {");
  code.Line("inline constexpr double inf = std::numeric_limits<double>::infinity();");
  code.Linef("inline constexpr double rho_max = {};  // robustness of `true`",
             CppDouble(model.rho_max));
  code.Line("// min and max that propagate NaN (std::fmin and std::fmax drop it).");
  code.Line(
      "inline double min(double a, double b) noexcept { return (b < a || b != "
      "b) ? b : a; }");
  code.Line(
      "inline double max(double a, double b) noexcept { return (b > a || b != "
      "b) ? b : a; }");
  code.Line("// Plain min and max (one instruction each), for operands that cannot be NaN unless");
  code.Line("// the kernel's NaN flag is set, in which case the kernel returns NaN anyway.");
  code.Line("inline double min_fast(double a, double b) noexcept { return b < a ? b : a; }");
  code.Line("inline double max_fast(double a, double b) noexcept { return b > a ? b : a; }");
  if (uses_sqrt) EmitSqrtHelpers(code);
  // Helpers of the gradient and smooth kernels (codegen_grad.cc, issue 6).
  if (!model.outputs.empty()) {
    for (const std::string& line : GradHelperLines()) code.Line(line);
  }
  code.Line("}  // namespace detail");
  code.Line("");
  code.Line("/// A state field: its components are [offset, offset + size) of a row.");
  code.Line("struct Field {");
  code.Line("  const char* name;");
  code.Line("  std::size_t offset;");
  code.Line("  std::size_t size;");
  code.Line("  bool bounded;  // declared with `in [lo, hi]`");
  code.Line("  double lo;");
  code.Line("  double hi;");
  code.Line("};");
  code.Linef("inline constexpr Field fields[{}] = {{",
             std::max<std::size_t>(model.fields.size(), 1));
  for (const Field& f : model.fields) {
    code.Linef("    {{\"{}\", {}, {}, {}, {}, {}}},", f.name, f.offset, f.size,
               f.has_bounds ? "true" : "false", CppDouble(f.has_bounds ? f.lo : 0),
               CppDouble(f.has_bounds ? f.hi : 0));
  }
  if (model.fields.empty()) code.Line("    {\"\", 0, 0, false, 0.0, 0.0},  // no fields");
  code.Line("};");
  code.Line("");
  code.Line("/// A comparison: robustness = margin / scale at one time step.");
  code.Line("struct Atom {");
  code.Line("  const char* text;");
  code.Line("  double scale;");
  code.Line("};");
  code.Linef("inline constexpr Atom atoms[{}] = {{", std::max<std::size_t>(model.atoms.size(), 1));
  for (const Atom& a : model.atoms) {
    code.Linef("    {{\"{}\", {}}},", CppStringBody(a.text), CppDouble(a.scale));
  }
  if (model.atoms.empty()) code.Line("    {\"\", 1.0},  // no atoms");
  code.Line("};");
  for (KernelEmitter& emitter : emitters) {
    code.Line("");
    emitter.Emit();
  }
  code.Line("");
  code.Linef("}}  // namespace {}", ns);
  code.Line("");
  code.Linef("#endif  // {}", guard);
  return code.str();
}

}  // namespace tltl
