// The gradient and smooth kernels (docs/gradients.md). Each formula gets one evaluation
// template, `detail::NAME_eval<C>`, that runs the same recurrences as the exact kernel (the
// linear sweep or the column evaluation, transcribed from codegen.cc) on values of type
// `detail::gv` with the min, max and negation of a context C:
//   hard_ctx  exact min/max; each value carries the code of the atom value (atom, step, sign)
//             it equals, so the subgradient is that atom's gradient at that step;
//   soft_ctx  log-sum-exp soft-min/max of temperature beta (values only);
//   tape_ctx  the same soft operations, each recorded on a tape (its two operands and partial
//             derivatives) for one reverse sweep.
// The atoms' arithmetic is differentiated symbolically (derivative.cc) into one straight-line
// vector-Jacobian product per formula, `detail::NAME_vjp`.
#include "codegen_grad.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "code_writer.h"
#include "codegen.h"
#include "derivative.h"
#include "kernel_plan.h"

namespace tltl {

namespace {

using Lines = CodeWriter;

// A bound on |smooth - exact| in units of 1/beta: ln2 * c_ln2 + ln(N) * c_lnn + N ln2 * c_nln2
// + c_const (docs/gradients.md derives it); each coefficient is the maximum over operands, so
// the sum bounds the maximum of the operands' bounds.
struct SoftBound {
  double ln2 = 0, lnn = 0, nln2 = 0, constant = 0;
  static SoftBound Max(const SoftBound& x, const SoftBound& y) {
    return {std::max(x.ln2, y.ln2), std::max(x.lnn, y.lnn), std::max(x.nln2, y.nln2),
            std::max(x.constant, y.constant)};
  }
};

class GradEmitter {
 public:
  GradEmitter(const Model& model, const FormulaDef& def)
      : model_(model), def_(def), plan_(PlanKernel(model, def.root)) {
    rho_inf_ = std::isinf(model.rho_max);
    for (NodeId id : plan_.nodes) {
      const FormulaNode& n = Node(id);
      if (!n.bounded) continue;
      std::int64_t size = n.hi + 1;
      buffer_doubles_ += n.op == FormulaOp::kUntil ? 2 * size : size;
    }
    linear_ = plan_.kind == KernelClass::kLinear;
    stack_buffers_ = linear_ && buffer_doubles_ <= kMaxStackBuffer;
    for (std::size_t k = 0; k < plan_.atoms.size(); ++k) slot_[plan_.atoms[k]] = k;
  }

  std::vector<std::string> Emit() {
    // The evaluation template first (it counts the operations the tape needs).
    Lines eval;
    if (linear_) {
      EmitLinear(eval);
    } else {
      EmitColumns(eval);
    }
    const std::string& name = def_.name;
    const std::size_t k = plan_.atoms.size();
    Lines& c = out_;
    c.Linef("// {}: gradient and smooth kernels (docs/gradients.md). {}", name, CostComment());
    c.Line("namespace detail {");
    c.Linef("/// Formula operations `{}_eval` performs at most for n steps (the tape's length).",
            name);
    c.Linef("inline constexpr std::size_t {}_ops(std::size_t n) noexcept {{ return {}; }}", name,
            OpsExpr());
    c.Linef("/// Doubles of work memory `{}_eval` needs for n steps.", name);
    c.Linef("inline constexpr std::size_t {}_eval_size(std::size_t n) noexcept {{ return {}; }}",
            name, EvalSizeExpr());
    c.Append(eval.lines());
    if (k > 0) {
      c.Line("");
      c.Linef("/// Adds sum over j of w[j] * d(atom j of {}) / d(state row s) to g.", name);
      c.Open(fmt::format(
          "inline void {}_vjp(const double* s, const double* w, double* g) noexcept {{", name));
      c.Line("static_cast<void>(s);");
      c.Line("static_cast<void>(w);");
      c.Line("static_cast<void>(g);");
      std::vector<AdjointSeed> seeds;
      for (std::size_t j = 0; j < k; ++j) {
        const Atom& atom = model_.atoms[plan_.atoms[j]];
        std::string w = fmt::format("w[{}]", j);
        if (atom.scale != 1) w += " * " + CppDouble(1 / atom.scale);
        seeds.push_back({atom.margin, w});
      }
      c.Append(EmitAdjointCode(model_.arith, plan_.scalars, seeds, "g"));
      c.Close();
    }
    c.Line("}  // namespace detail");
    c.Line("");
    // Work size.
    c.Linef("/// Doubles of work memory `{0}_grad(states, n, grad, work)` and", name);
    c.Linef("/// `{}_smooth_grad(states, n, beta, grad, work)` need for n steps.", name);
    c.Open(fmt::format("inline constexpr std::size_t {}_grad_work_size(std::size_t n) noexcept {{",
                       name));
    c.Linef("return detail::{0}_eval_size(n) + 5 * detail::{0}_ops(n) + 1 + n * {1};", name, k);
    c.Close();
    c.Line("");
    // The exact gradient.
    c.Linef("/// rho({}, 0, n-1), and its subgradient in grad (n x state_dim, row-major): the",
            name);
    c.Line(
        "/// gradient of the atom value the min/max recurrences select (ties: the first operand).");
    c.Linef("/// `work`: {}_grad_work_size(n) doubles. NaN (and a NaN gradient) when a read state",
            name);
    c.Line("/// is NaN; NaN when n == 0.");
    c.Open(
        fmt::format("inline double {}_grad(const double* states, std::size_t n, double* grad, "
                    "double* work) noexcept {{",
                    name));
    c.Line("if (n == 0) return std::numeric_limits<double>::quiet_NaN();");
    c.Line("detail::hard_ctx cx;");
    c.Linef("const detail::gv r = detail::{}_eval(states, n, cx, work);", name);
    c.Line("const double fill = r.v != r.v ? r.v : 0.0;");
    c.Line("for (std::size_t k = 0; k < n * state_dim; ++k) grad[k] = fill;");
    if (k > 0) {
      c.Open("if (r.c != 0.0 && r.v == r.v) {");
      c.Line("const std::size_t code = static_cast<std::size_t>(std::fabs(r.c)) - 1;");
      c.Linef("const std::size_t t = code / {0}, j = code % {0};", k);
      c.Linef("double* const w = work + detail::{}_eval_size(n);", name);
      c.Linef("for (std::size_t k = 0; k < {}; ++k) w[k] = 0.0;", k);
      c.Line("w[j] = r.c < 0.0 ? -1.0 : 1.0;");
      c.Linef("detail::{}_vjp(states + t * state_dim, w, grad + t * state_dim);", name);
      c.Close();
    }
    c.Line("return r.v;");
    c.Close();
    c.Line("");
    // The smooth value.
    SoftBound b = Bound(plan_.root);
    c.Linef("/// The smooth robustness: the recurrences of `{}` with every min/max replaced by",
            name);
    c.Line(
        "/// the soft-min/max of temperature beta (finite, > 0); NaN when n == 0 or a read state");
    c.Linef("/// is NaN. |{}_smooth - {}| <= ({}) / beta.", name, name, BoundText(b));
    c.Open(fmt::format(
        "inline double {}_smooth(const double* states, std::size_t n, double beta) noexcept {{",
        name));
    c.Line("if (n == 0) return std::numeric_limits<double>::quiet_NaN();");
    c.Line("detail::soft_ctx cx{beta};");
    if (stack_buffers_) {
      c.Linef("return detail::{}_eval(states, n, cx, nullptr).v;", name);
    } else {
      c.Open("try {");
      c.Linef("std::vector<double> work(detail::{}_eval_size(n) + 1);", name);
      c.Linef("return detail::{}_eval(states, n, cx, work.data()).v;", name);
      c.Middle("} catch (...) {");
      c.Line("return std::numeric_limits<double>::quiet_NaN();");
      c.Close();
    }
    c.Close();
    c.Line("");
    // The smooth gradient.
    c.Linef("/// {}_smooth(states, n, beta) and its gradient in grad (n x state_dim, row-major);",
            name);
    c.Linef("/// `work`: {}_grad_work_size(n) doubles. NaN (and a NaN gradient) as {}_smooth.",
            name, name);
    c.Open(fmt::format(
        "inline double {}_smooth_grad(const double* states, std::size_t n, double beta, "
        "double* grad, double* work) noexcept {{",
        name));
    c.Line("if (n == 0) return std::numeric_limits<double>::quiet_NaN();");
    c.Linef("double* const tape = work + detail::{}_eval_size(n);", name);
    c.Linef("double* const adj = tape + 4 * detail::{}_ops(n);", name);
    c.Linef("const std::size_t base = 1 + n * {};  // codes: 0 constant, then atoms, then ops", k);
    c.Line("detail::tape_ctx cx{beta, tape, static_cast<double>(base), 0};");
    c.Linef("const detail::gv r = detail::{}_eval(states, n, cx, work);", name);
    c.Line("const double fill = r.v != r.v ? r.v : 0.0;");
    c.Line("for (std::size_t k = 0; k < n * state_dim; ++k) grad[k] = fill;");
    c.Line("if (r.v != r.v) return r.v;");
    c.Line("for (std::size_t k = 0; k < base + cx.next; ++k) adj[k] = 0.0;");
    c.Line("adj[static_cast<std::size_t>(std::fabs(r.c))] = r.c < 0.0 ? -1.0 : 1.0;");
    c.Open("for (std::size_t k = cx.next; k-- > 0;) {");
    c.Line("const double* const e = tape + 4 * k;");
    c.Line("const double a = adj[base + k];");
    c.Line("adj[static_cast<std::size_t>(e[0])] += e[1] * a;");
    c.Line("adj[static_cast<std::size_t>(e[2])] += e[3] * a;");
    c.Close();
    if (k > 0) {
      c.Open("for (std::size_t i = 0; i < n; ++i) {");
      c.Linef("detail::{}_vjp(states + i * state_dim, adj + 1 + i * {}, grad + i * state_dim);",
              name, k);
      c.Close();
    }
    c.Line("return r.v;");
    c.Close();
    return out_.lines();
  }

 private:
  const FormulaNode& Node(NodeId id) const { return model_.formulas.node(id); }

  // ---- operation counting (the tape length) ------------------------------------------------

  // A loop around the code emitted next: `trip` iterations, or 0 for "at most n".
  void PushLoop(std::int64_t trip) { loops_.push_back(trip); }
  void PopLoop() { loops_.pop_back(); }
  void Count() {
    std::int64_t mult = 1;
    int power = 0;
    for (std::int64_t t : loops_) {
      if (t == 0) {
        ++power;
      } else {
        mult *= t;
      }
    }
    ops_[power] += mult;
  }
  std::string Mn(const std::string& a, const std::string& b) {
    Count();
    return fmt::format("cx.min({}, {})", a, b);
  }
  std::string Mx(const std::string& a, const std::string& b) {
    Count();
    return fmt::format("cx.max({}, {})", a, b);
  }
  std::string Op(bool max, const std::string& a, const std::string& b) {
    return max ? Mx(a, b) : Mn(a, b);
  }
  static std::string Ng(const std::string& a) { return fmt::format("cx.neg({})", a); }
  static std::string Cst(const std::string& v) { return fmt::format("cx.cst({})", v); }
  static std::string R() { return "detail::rho_max"; }
  static std::string NegR() { return "-detail::rho_max"; }

  std::string OpsExpr() const {
    std::string out;
    for (const auto& [power, coef] : ops_) {
      if (coef == 0) continue;
      std::string term = std::to_string(coef);
      for (int p = 0; p < power; ++p) term += " * n";
      out += (out.empty() ? "" : " + ") + term;
    }
    return out.empty() ? "0 * n" : "0 * n + " + out;
  }

  std::string EvalSizeExpr() const {
    if (linear_) {
      return stack_buffers_ ? "0 * n" : fmt::format("0 * n + {}", 2 * buffer_doubles_);
    }
    return fmt::format("2 * {} * n + 2 * {} * (n * (n + 1) / 2)", arrays_.size(), matrices_.size());
  }

  std::string CostComment() const {
    switch (plan_.kind) {
      case KernelClass::kLinear:
        return "O(N) time and work memory (the tape).";
      case KernelClass::kQuadratic:
        return "O(N^2) time and work memory (the tape holds every column's operations).";
      case KernelClass::kCubic:
        return "O(N^3) time and work memory (the tape holds every operation).";
    }
    return "";
  }

  // ---- the smoothing bound ------------------------------------------------------------------

  SoftBound Bound(NodeId id) {
    auto it = bounds_.find(id);
    if (it != bounds_.end()) return it->second;
    const FormulaNode& n = Node(id);
    SoftBound b;
    switch (n.op) {
      case FormulaOp::kTrue:
      case FormulaOp::kFalse:
      case FormulaOp::kAtom:
        break;
      case FormulaOp::kNot:
      case FormulaOp::kNext:
        b = Bound(n.a);
        break;
      case FormulaOp::kAnd:
      case FormulaOp::kOr:
      case FormulaOp::kImplies:
        b = SoftBound::Max(Bound(n.a), Bound(n.b));
        b.ln2 += 1;
        break;
      case FormulaOp::kEventually:
      case FormulaOp::kAlways:
        b = Bound(n.a);
        if (n.bounded) {
          b.constant += std::log(static_cast<double>(n.hi - n.lo + 1));
        } else {
          b.lnn += 1;
        }
        break;
      case FormulaOp::kUntil:
      case FormulaOp::kThen:
        b = SoftBound::Max(Bound(n.a), Bound(n.b));
        b.nln2 += 2;
        b.ln2 += 1;
        break;
    }
    bounds_[id] = b;
    return b;
  }

  static std::string BoundText(const SoftBound& b) {
    std::string out;
    auto term = [&](double c, const char* what) {
      if (c == 0) return;
      std::string coef = c == 1 ? "" : fmt::format("{} ", c);
      out += (out.empty() ? "" : " + ") + coef + what;
    };
    term(b.ln2, "ln 2");
    term(b.lnn, "ln N");
    term(b.nln2, "N ln 2");
    if (b.constant != 0) out += (out.empty() ? "" : " + ") + fmt::format("{:.6g}", b.constant);
    return out.empty() ? "0" : out;
  }

  // ---- atoms --------------------------------------------------------------------------------

  // The atoms at state row `s` (time index i) as leaves `lJ`.
  void EmitAtoms(Lines& c) {
    for (NodeId id : plan_.scalars) {
      if (model_.arith.node(id).op == ScalarOp::kState) continue;
      c.Linef("const double a{} = {};", id, ScalarExprCpp(model_.arith, id));
    }
    const std::size_t k = plan_.atoms.size();
    for (NodeId j : plan_.atoms) {
      const Atom& atom = model_.atoms[j];
      std::string margin = ScalarOperandCpp(model_.arith, atom.margin);
      if (atom.scale == 1) {
        c.Linef("const double p{} = {};", j, margin);
      } else {
        c.Linef("const double p{} = {} * {};", j, margin, CppDouble(1 / atom.scale));
      }
      c.Linef("const gv l{} = cx.leaf(p{}, static_cast<double>(i * {} + {}));", j, j, k,
              slot_[j] + 1);
    }
  }

  // ---- the linear sweep ---------------------------------------------------------------------

  std::string Val(NodeId id) const {
    const FormulaNode& n = Node(id);
    switch (n.op) {
      case FormulaOp::kTrue:
        return Cst(R());
      case FormulaOp::kFalse:
        return Cst(NegR());
      case FormulaOp::kAtom:
        return fmt::format("l{}", n.a);
      case FormulaOp::kEventually:
      case FormulaOp::kAlways:
        if (!n.bounded) return fmt::format("g{}", id);
        return fmt::format("f{}", id);
      default:
        return fmt::format("f{}", id);
    }
  }

  bool NeedsLast() const {
    for (NodeId id : plan_.nodes) {
      const FormulaNode& n = Node(id);
      if ((n.op == FormulaOp::kUntil && !n.bounded) || n.op == FormulaOp::kThen) return true;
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

  void Buffer(Lines& c, const std::string& var, std::int64_t size, const std::string& init) {
    if (stack_buffers_) {
      c.Linef("double {}_[{}];", var, 2 * size);
      c.Linef("const gbuf {0}{{{0}_, {0}_ + {1}}};", var, size);
    } else {
      c.Linef("const gbuf {}{{work + {}, work + {}}};", var, work_offset_, work_offset_ + size);
      work_offset_ += 2 * size;
    }
    c.Linef("for (std::size_t k = 0; k < {}; ++k) {}.set(k, {});", size, var, init);
  }

  void Shift(Lines& c, const std::string& buf, std::int64_t hi, const std::string& value) {
    if (hi > 0) {
      c.Linef("for (std::size_t k = {}; k > 0; --k) {}.set(k, {}.get(k - 1));", hi, buf, buf);
    }
    c.Linef("{}.set(0, {});", buf, value);
  }

  void EmitHead(Lines& c) {
    c.Line("");
    c.Linef("/// The {} of `{}` on values with the min/max of context C.",
            linear_ ? "backward sweep" : "column evaluation", def_.name);
    c.Line("template <class C>");
    c.Open(fmt::format(
        "inline gv {}_eval(const double* states, std::size_t n, C& cx, double* work) noexcept {{",
        def_.name));
    c.Line("static_cast<void>(cx);");
    if (stack_buffers_) c.Line("static_cast<void>(work);");
    if (!plan_.reads_state) c.Line("static_cast<void>(states);");
  }

  void EmitLinear(Lines& c) {
    EmitHead(c);
    for (NodeId id : plan_.nodes) {
      const FormulaNode& n = Node(id);
      switch (n.op) {
        case FormulaOp::kNext:
          c.Linef("gv x{} = {};", id, Cst(NegR()));
          break;
        case FormulaOp::kEventually:
        case FormulaOp::kAlways: {
          std::string identity =
              Cst(n.op == FormulaOp::kEventually ? "-detail::inf" : "detail::inf");
          if (!n.bounded) {
            c.Linef("gv g{} = {};", id, identity);
          } else {
            Buffer(c, fmt::format("b{}", id), n.hi + 1, identity);
          }
          break;
        }
        case FormulaOp::kUntil:
          if (!n.bounded) {
            c.Linef("gv u{} = {};", id, Cst("-detail::inf"));
          } else {
            Buffer(c, fmt::format("b{}", id), n.hi + 1, Cst("detail::inf"));
            Buffer(c, fmt::format("q{}", id), n.hi + 1, Cst("-detail::inf"));
          }
          break;
        case FormulaOp::kThen:
          c.Linef("gv m{} = {};", id, Cst("-detail::inf"));
          c.Linef("gv v{} = {};", id, Cst("-detail::inf"));
          break;
        default:
          break;
      }
    }
    c.Linef("gv result = {};", Cst("0.0"));
    c.Open("for (std::size_t i = n; i-- > 0;) {");
    PushLoop(0);
    if (plan_.reads_state) c.Line("const double* const s = states + i * state_dim;");
    if (NeedsLast()) c.Line("const bool last = i + 1 == n;");
    if (NeedsRem()) c.Line("const std::size_t rem = n - 1 - i;  // steps after this one");
    EmitAtoms(c);
    for (NodeId id : plan_.nodes) EmitStepNode(c, id);
    for (NodeId id : plan_.nodes) {
      const FormulaNode& n = Node(id);
      if (n.op == FormulaOp::kNext) c.Linef("x{} = {};", id, Val(n.a));
    }
    c.Linef("result = {};", Val(plan_.root));
    PopLoop();
    c.Close();
    c.Line("return result;");
    c.Close();
  }

  void EmitStepNode(Lines& c, NodeId id) {
    const FormulaNode& n = Node(id);
    if (IsLeaf(n.op)) return;
    std::string a = Val(n.a);
    std::string b = IsBinary(n.op) ? Val(n.b) : "";
    switch (n.op) {
      case FormulaOp::kNot:
        c.Linef("const gv f{} = {};", id, Ng(a));
        break;
      case FormulaOp::kAnd:
        c.Linef("const gv f{} = {};", id, Mn(a, b));
        break;
      case FormulaOp::kOr:
        c.Linef("const gv f{} = {};", id, Mx(a, b));
        break;
      case FormulaOp::kImplies:
        c.Linef("const gv f{} = {};", id, Mx(Ng(a), b));
        break;
      case FormulaOp::kNext:
        c.Linef("const gv f{0} = x{0};", id);
        break;
      case FormulaOp::kEventually:
      case FormulaOp::kAlways: {
        bool ev = n.op == FormulaOp::kEventually;
        if (!n.bounded) {
          c.Linef("g{0} = {1};", id, Op(ev, a, fmt::format("g{}", id)));
          break;
        }
        std::string buf = fmt::format("b{}", id);
        Shift(c, buf, n.hi, a);
        c.Linef("gv r{} = {}.get({});", id, buf, n.lo);
        if (n.hi > n.lo) {
          PushLoop(n.hi - n.lo);
          c.Linef("for (std::size_t k = {}; k <= {}; ++k) r{} = {};", n.lo + 1, n.hi, id,
                  Op(ev, fmt::format("r{}", id), buf + ".get(k)"));
          PopLoop();
        }
        if (!rho_inf_ && n.lo > 0) {
          c.Linef("const gv f{0} = rem < {1} ? {2} : r{0};  // empty window", id, n.lo,
                  Cst(ev ? NegR() : R()));
        } else {
          c.Linef("const gv f{0} = r{0};", id);
        }
        break;
      }
      case FormulaOp::kUntil:
        if (!n.bounded) {
          c.Linef("const gv v{0} = last ? {1} : {2};", id, Cst("-detail::inf"),
                  Mn(a, fmt::format("u{}", id)));
          c.Linef("u{0} = {1};", id, Mx(b, fmt::format("v{}", id)));
          if (rho_inf_) {
            c.Linef("const gv f{0} = u{0};", id);
          } else {
            c.Linef("const gv f{0} = {1};", id, Mx(Mn(b, Cst(R())), fmt::format("v{}", id)));
          }
        } else {
          std::string bb = fmt::format("b{}", id), qq = fmt::format("q{}", id);
          std::string run = fmt::format("run{}", id), r = fmt::format("r{}", id);
          Shift(c, bb, n.hi, a);
          Shift(c, qq, n.hi, b);
          c.Linef("gv {} = {};", run, Cst(R()));
          if (n.lo > 0) {
            PushLoop(n.lo);
            c.Linef("for (std::size_t k = 0; k < {}; ++k) {} = k == 0 ? {}.get(k) : {};", n.lo, run,
                    bb, Mn(run, bb + ".get(k)"));
            PopLoop();
          }
          c.Linef("gv {} = {};", r, Cst("-detail::inf"));
          PushLoop(n.hi - n.lo + 1);
          c.Open(fmt::format("for (std::size_t k = {}; k <= {}; ++k) {{", n.lo, n.hi));
          c.Linef("const gv term = {};", Mn(qq + ".get(k)", run));
          c.Linef("{} = {};", r, Mx(r, fmt::format("k <= rem ? term : {}", Cst("-detail::inf"))));
          c.Linef("{} = k == 0 ? {}.get(k) : {};", run, bb, Mn(run, bb + ".get(k)"));
          c.Close();
          PopLoop();
          if (!rho_inf_ && n.lo > 0) {
            c.Linef("const gv f{0} = rem < {1} ? {2} : r{0};  // empty window", id, n.lo,
                    Cst(NegR()));
          } else {
            c.Linef("const gv f{0} = r{0};", id);
          }
        }
        break;
      case FormulaOp::kThen: {
        std::string m = fmt::format("m{}", id), v = fmt::format("v{}", id);
        c.Linef("{0} = last ? {1} : {2};", v, Cst("-detail::inf"), Mx(Mn(a, m), v));
        c.Linef("{} = {};", m, Mx(b, m));
        c.Linef("const gv f{} = {};", id, Mx(Mn(b, Cst(NegR())), v));
        break;
      }
      default:
        break;
    }
  }

  // ---- the column evaluation ----------------------------------------------------------------

  bool NeedsMatrix(NodeId id) const {
    const FormulaNode& n = Node(id);
    if (n.op != FormulaOp::kUntil && n.op != FormulaOp::kThen) return false;
    if (plan_.left_safe[n.a]) return false;
    return n.bounded || !plan_.window_independent[n.b];
  }

  std::string CVal(NodeId id, const std::string& a) const {
    const FormulaNode& n = Node(id);
    if (n.op == FormulaOp::kTrue) return Cst(R());
    if (n.op == FormulaOp::kFalse) return Cst(NegR());
    if (plan_.window_independent[id]) return fmt::format("t{}.get({})", id, a);
    return fmt::format("c{}.get({})", id, a);
  }

  void EmitColumns(Lines& c) {
    for (NodeId id : plan_.nodes) {
      const FormulaNode& n = Node(id);
      if (n.op == FormulaOp::kTrue || n.op == FormulaOp::kFalse) continue;
      arrays_.push_back(plan_.window_independent[id] ? fmt::format("t{}", id)
                                                     : fmt::format("c{}", id));
      if (NeedsMatrix(id)) matrices_.push_back(fmt::format("m{}", id));
    }
    EmitHead(c);
    if (!matrices_.empty()) c.Line("const std::size_t tri = n * (n + 1) / 2;");
    for (std::size_t k = 0; k < arrays_.size(); ++k) {
      c.Linef("const gbuf {0}{{work + {1} * n, work + {2} * n}};", arrays_[k], 2 * k, 2 * k + 1);
    }
    for (std::size_t k = 0; k < matrices_.size(); ++k) {
      c.Linef("const gbuf {0}{{work + {1} * n + {2} * tri, work + {1} * n + {3} * tri}};",
              matrices_[k], 2 * arrays_.size(), 2 * k, 2 * k + 1);
    }
    c.Open("for (std::size_t i = 0; i < n; ++i) {");
    PushLoop(0);
    if (plan_.reads_state) c.Line("const double* const s = states + i * state_dim;");
    EmitAtoms(c);
    for (NodeId id : plan_.nodes) {
      if (!plan_.window_independent[id]) continue;
      const FormulaNode& n = Node(id);
      std::string a = n.op == FormulaOp::kAtom ? "" : CVal(n.a, "i");
      std::string b = IsBinary(n.op) ? CVal(n.b, "i") : "";
      switch (n.op) {
        case FormulaOp::kAtom:
          c.Linef("t{}.set(i, l{});", id, n.a);
          break;
        case FormulaOp::kNot:
          c.Linef("t{}.set(i, {});", id, Ng(a));
          break;
        case FormulaOp::kAnd:
          c.Linef("t{}.set(i, {});", id, Mn(a, b));
          break;
        case FormulaOp::kOr:
          c.Linef("t{}.set(i, {});", id, Mx(a, b));
          break;
        case FormulaOp::kImplies:
          c.Linef("t{}.set(i, {});", id, Mx(Ng(a), b));
          break;
        default:
          break;
      }
    }
    PopLoop();
    c.Close();
    c.Open("for (std::size_t e = 0; e < n; ++e) {");
    PushLoop(0);
    for (NodeId id : plan_.nodes) {
      if (plan_.window_independent[id]) continue;
      EmitColumn(c, id);
    }
    PopLoop();
    c.Close();
    c.Linef("return {};", CVal(plan_.root, "0"));
    c.Close();
  }

  void EmitColumn(Lines& c, NodeId id) {
    const FormulaNode& n = Node(id);
    auto va = [&](const std::string& a) { return CVal(n.a, a); };
    auto vb = [&](const std::string& a) { return CVal(n.b, a); };
    std::string col = fmt::format("c{}", id);
    PushLoop(0);  // every column loop runs at most n times
    switch (n.op) {
      case FormulaOp::kNot:
        c.Linef("for (std::size_t a = 0; a <= e; ++a) {}.set(a, {});", col, Ng(va("a")));
        break;
      case FormulaOp::kAnd:
      case FormulaOp::kOr:
        c.Linef("for (std::size_t a = 0; a <= e; ++a) {}.set(a, {});", col,
                Op(n.op == FormulaOp::kOr, va("a"), vb("a")));
        break;
      case FormulaOp::kImplies:
        c.Linef("for (std::size_t a = 0; a <= e; ++a) {}.set(a, {});", col,
                Mx(Ng(va("a")), vb("a")));
        break;
      case FormulaOp::kNext:
        c.Linef("for (std::size_t a = 0; a < e; ++a) {}.set(a, {});", col, va("a + 1"));
        c.Linef("{}.set(e, {});", col, Cst(NegR()));
        break;
      case FormulaOp::kEventually:
      case FormulaOp::kAlways: {
        bool ev = n.op == FormulaOp::kEventually;
        if (!n.bounded) {
          c.Linef("{}.set(e, {});", col, va("e"));
          c.Linef("for (std::size_t a = e; a-- > 0;) {}.set(a, {});", col,
                  Op(ev, va("a"), col + ".get(a + 1)"));
          break;
        }
        c.Open("for (std::size_t a = 0; a <= e; ++a) {");
        c.Linef("const std::size_t lo = a + {};", n.lo);
        c.Linef("const std::size_t hi = a + {0} < e ? a + {0} : e;", n.hi);
        c.Linef("gv r = {};", Cst(ev ? NegR() : R()));
        c.Open("if (lo <= hi) {");
        c.Linef("r = {};", va("lo"));
        PushLoop(n.hi - n.lo > 0 ? n.hi - n.lo : 1);
        c.Linef("for (std::size_t t = lo + 1; t <= hi; ++t) r = {};", Op(ev, "r", va("t")));
        PopLoop();
        c.Close();
        c.Linef("{}.set(a, r);", col);
        c.Close();
        break;
      }
      case FormulaOp::kUntil:
      case FormulaOp::kThen:
        EmitUntilColumn(c, id);
        break;
      default:
        break;
    }
    PopLoop();
  }

  // Called inside one "at most n" loop level (the column's).
  void EmitUntilColumn(Lines& c, NodeId id) {
    const FormulaNode& n = Node(id);
    bool until = n.op == FormulaOp::kUntil;
    bool inner_max = !until;  // how the left operand is combined
    std::string empty_inner = until ? Cst(R()) : Cst(NegR());
    std::string col = fmt::format("c{}", id);
    auto va = [&](const std::string& a) { return CVal(n.a, a); };
    auto vb = [&](const std::string& a) { return CVal(n.b, a); };
    if (NeedsMatrix(id)) {
      std::string m = fmt::format("m{}", id), row = fmt::format("row{}", id);
      c.Linef("const gbuf {0}{{{1}.v + e * (e + 1) / 2, {1}.c + e * (e + 1) / 2}};", row, m);
      c.Linef("{}.set(e, {});", row, empty_inner);
      c.Linef("for (std::size_t a = e; a-- > 0;) {0}.set(a, a + 1 == e ? {1} : {2});", row, va("a"),
              Op(inner_max, va("a"), row + ".get(a + 1)"));
      c.Open("for (std::size_t a = 0; a <= e; ++a) {");
      if (n.bounded) {
        c.Linef("const std::size_t lo = a + {};", n.lo);
        c.Linef("const std::size_t hi = a + {0} < e ? a + {0} : e;", n.hi);
      } else {
        c.Line("const std::size_t lo = a;");
        c.Line("const std::size_t hi = e;");
      }
      c.Linef("gv r = {};", Cst(NegR()));
      c.Open("if (lo <= hi) {");
      c.Linef("r = {};", Mn(vb("lo"), m + ".get(lo * (lo + 1) / 2 + a)"));
      PushLoop(0);
      c.Linef("for (std::size_t t = lo + 1; t <= hi; ++t) r = {};",
              Mx("r", Mn(vb("t"), m + ".get(t * (t + 1) / 2 + a)")));
      PopLoop();
      c.Close();
      c.Linef("{}.set(a, r);", col);
      c.Close();
      return;
    }
    if (plan_.left_safe[n.a] && !n.bounded) {
      c.Open("{");
      if (until) {
        c.Linef("gv w = {};", Cst("-detail::inf"));
        c.Open("for (std::size_t a = e + 1; a-- > 0;) {");
        c.Linef("const gv v = a == e ? {} : {};", Cst("-detail::inf"), Mn(va("a"), "w"));
        c.Linef("w = {};", Mx(vb("a"), "v"));
        if (rho_inf_) {
          c.Linef("{}.set(a, w);", col);
        } else {
          c.Linef("{}.set(a, {});", col, Mx(Mn(vb("a"), Cst(R())), "v"));
        }
      } else {
        c.Linef("gv m = {0}, v = {0};", Cst("-detail::inf"));
        c.Open("for (std::size_t a = e + 1; a-- > 0;) {");
        c.Linef("v = a == e ? {} : {};", Cst("-detail::inf"), Mx(Mn(va("a"), "m"), "v"));
        c.Linef("m = {};", Mx(vb("a"), "m"));
        c.Linef("{}.set(a, {});", col, Mx(Mn(vb("a"), Cst(NegR())), "v"));
      }
      c.Close();
      c.Close();
      return;
    }
    if (plan_.left_safe[n.a]) {
      c.Open("for (std::size_t a = 0; a <= e; ++a) {");
      c.Linef("const std::size_t lo = a + {};", n.lo);
      c.Linef("const std::size_t hi = a + {0} < e ? a + {0} : e;", n.hi);
      c.Linef("gv r = {};", Cst(NegR()));
      c.Open("if (lo <= hi) {");
      c.Linef("gv run = {};", Cst(R()));
      PushLoop(n.lo > 0 ? n.lo : 1);
      c.Linef("for (std::size_t t = a; t < lo; ++t) run = t == a ? {} : {};", va("t"),
              Mn("run", va("t")));
      PopLoop();
      c.Linef("r = {};", Cst("-detail::inf"));
      PushLoop(n.hi - n.lo + 1);
      c.Open("for (std::size_t t = lo; t <= hi; ++t) {");
      c.Linef("r = {};", Mx("r", Mn(vb("t"), "run")));
      c.Linef("run = t == a ? {} : {};", va("t"), Mn("run", va("t")));
      c.Close();
      PopLoop();
      c.Close();
      c.Linef("{}.set(a, r);", col);
      c.Close();
      return;
    }
    // A temporal left operand with a window-independent right operand: extend the column of
    // e - 1 by the term t' = e.
    c.Open("{");
    c.Linef("const gv qe = {};", vb("e"));
    PopLoop();  // these two run once per column
    c.Linef("{}.set(e, {});", col, Mn("qe", until ? Cst(R()) : Cst(NegR())));
    PushLoop(0);
    c.Linef("gv run = {};", Cst("0.0"));
    c.Open("for (std::size_t a = e; a-- > 0;) {");
    c.Linef("run = a + 1 == e ? {} : {};", va("a"), Op(inner_max, va("a"), "run"));
    c.Linef("{0}.set(a, {1});", col, Mx(col + ".get(a)", Mn("qe", "run")));
    c.Close();
    c.Close();
  }

  const Model& model_;
  const FormulaDef& def_;
  KernelPlan plan_;
  Lines out_;
  bool rho_inf_ = true;
  bool linear_ = true;
  bool stack_buffers_ = true;
  std::int64_t buffer_doubles_ = 0;
  std::int64_t work_offset_ = 0;
  std::map<NodeId, std::size_t> slot_;
  std::vector<std::int64_t> loops_;
  std::map<int, std::int64_t> ops_;
  std::vector<std::string> arrays_, matrices_;
  std::map<NodeId, SoftBound> bounds_;
};

}  // namespace

std::vector<std::string> GradHelperLines() {
  return {
      "// ---- gradient and smooth kernels (docs/gradients.md) ----",
      "/// A value of the generic evaluation and its derivative code c: 0 for a constant,",
      "/// +-(1 + step * atoms + j) for (minus) the value of atom j at a step, and for tape_ctx",
      "/// the tape slot of the operation that made it.",
      "struct gv {",
      "  double v;",
      "  double c;",
      "};",
      "/// An array of gv as two arrays of doubles (values, codes).",
      "struct gbuf {",
      "  double* v;",
      "  double* c;",
      "  gv get(std::size_t k) const noexcept { return {v[k], c[k]}; }",
      "  void set(std::size_t k, gv x) const noexcept {",
      "    v[k] = x.v;",
      "    c[k] = x.c;",
      "  }",
      "};",
      "/// Exact min/max (as detail::min/max, NaN-propagating) that keep the selected operand's",
      "/// code: ties go to the first operand.",
      "struct hard_ctx {",
      "  static gv cst(double x) noexcept { return {x, 0.0}; }",
      "  static gv leaf(double x, double code) noexcept { return {x, code}; }",
      "  static gv neg(gv x) noexcept { return {-x.v, -x.c}; }",
      "  static gv min(gv x, gv y) noexcept {",
      "    const bool t = y.v < x.v || y.v != y.v;",
      "    return {t ? y.v : x.v, t ? y.c : x.c};",
      "  }",
      "  static gv max(gv x, gv y) noexcept {",
      "    const bool t = y.v > x.v || y.v != y.v;",
      "    return {t ? y.v : x.v, t ? y.c : x.c};",
      "  }",
      "};",
      "/// Soft-max of temperature beta: log(exp(beta a) + exp(beta b)) / beta, computed as",
      "/// max(a, b) + log1p(exp(-beta |a - b|)) / beta (exact for an infinite operand).",
      "inline double soft_max(double a, double b, double beta) noexcept {",
      "  const double d = a == b ? 0.0 : a - b;",
      "  return detail::max(a, b) + std::log1p(std::exp(-beta * std::fabs(d))) / beta;",
      "}",
      "/// Soft-min: -soft_max(-a, -b).",
      "inline double soft_min(double a, double b, double beta) noexcept {",
      "  const double d = a == b ? 0.0 : a - b;",
      "  return detail::min(a, b) - std::log1p(std::exp(-beta * std::fabs(d))) / beta;",
      "}",
      "/// Soft min/max, values only.",
      "struct soft_ctx {",
      "  double beta;",
      "  static gv cst(double x) noexcept { return {x, 0.0}; }",
      "  static gv leaf(double x, double) noexcept { return {x, 0.0}; }",
      "  static gv neg(gv x) noexcept { return {-x.v, 0.0}; }",
      "  gv min(gv x, gv y) const noexcept { return {soft_min(x.v, y.v, beta), 0.0}; }",
      "  gv max(gv x, gv y) const noexcept { return {soft_max(x.v, y.v, beta), 0.0}; }",
      "};",
      "/// Soft min/max that record each operation on the tape: the operands' codes (absolute)",
      "/// and their partial derivatives (signed), 4 doubles per operation.",
      "struct tape_ctx {",
      "  double beta;",
      "  double* tape;",
      "  double base;        // code of the first operation",
      "  std::size_t next;   // operations recorded",
      "  static gv cst(double x) noexcept { return {x, 0.0}; }",
      "  static gv leaf(double x, double code) noexcept { return {x, code}; }",
      "  static gv neg(gv x) noexcept { return {-x.v, -x.c}; }",
      "  gv record(double v, gv x, double wx, gv y, double wy) noexcept {",
      "    double* const e = tape + 4 * next;",
      "    e[0] = std::fabs(x.c);",
      "    e[1] = x.c < 0.0 ? -wx : wx;",
      "    e[2] = std::fabs(y.c);",
      "    e[3] = y.c < 0.0 ? -wy : wy;",
      "    return {v, base + static_cast<double>(next++)};",
      "  }",
      "  // The weights of soft_max: 1 / (1 + e) for the larger operand, e / (1 + e) for the",
      "  // other, e = exp(-beta |a - b|); soft_min the same with the smaller operand.",
      "  gv max(gv x, gv y) noexcept {",
      "    const double d = x.v == y.v ? 0.0 : x.v - y.v;",
      "    const double e = std::exp(-beta * std::fabs(d));",
      "    const double big = 1.0 / (1.0 + e), small = e * big;",
      "    const double v = detail::max(x.v, y.v) + std::log1p(e) / beta;",
      "    return record(v, x, d >= 0.0 ? big : small, y, d >= 0.0 ? small : big);",
      "  }",
      "  gv min(gv x, gv y) noexcept {",
      "    const double d = x.v == y.v ? 0.0 : x.v - y.v;",
      "    const double e = std::exp(-beta * std::fabs(d));",
      "    const double big = 1.0 / (1.0 + e), small = e * big;",
      "    const double v = detail::min(x.v, y.v) - std::log1p(e) / beta;",
      "    return record(v, x, d <= 0.0 ? big : small, y, d <= 0.0 ? small : big);",
      "  }",
      "};",
  };
}

std::vector<std::string> GradKernelLines(const Model& model, const FormulaDef& def,
                                         const std::string& ns) {
  static_cast<void>(ns);
  GradEmitter e(model, def);
  return e.Emit();
}

std::vector<std::string> GradSpecLines(const FormulaDef& def, const std::string& ns) {
  std::string q = "::" + ns + "::" + def.name;
  return {
      fmt::format("static std::size_t grad_work_size(std::size_t n) noexcept {{ return "
                  "{}_grad_work_size(n); }}",
                  q),
      "static double grad(const double* states, std::size_t n, double* g, double* work) noexcept {",
      fmt::format("  return {}_grad(states, n, g, work);", q),
      "}",
      "static double smooth(const double* states, std::size_t n, double beta) noexcept {",
      fmt::format("  return {}_smooth(states, n, beta);", q),
      "}",
      "static double smooth_grad(const double* states, std::size_t n, double beta, double* g,",
      "                          double* work) noexcept {",
      fmt::format("  return {}_smooth_grad(states, n, beta, g, work);", q),
      "}",
  };
}

}  // namespace tltl
