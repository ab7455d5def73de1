// The lowering step: plans every formula node's recurrence, window algorithm, NaN policy,
// buffers and costs, the batch square-root split, the work layout, the tape length and the
// smoothing bound (lower.h). Nothing here prints code.
#include "lower.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

namespace tltl {

void Poly::AddScaled(const Poly& other, std::int64_t factor) {
  for (const auto& [power, c] : other.coef) Add(power, factor * c);
  tri += factor * other.tri;
  for (const auto& [key, c] : other.clamped) AddClamped(key.first, key.second, factor * c);
}

Poly Poly::TimesN() const {
  Poly out;
  for (const auto& [power, c] : coef) out.Add(power + 1, c);
  out.Add(3, tri);  // n * n (n + 1) / 2 <= n^3
  for (const auto& [key, c] : clamped) out.AddClamped(key.first + 1, key.second, c);
  return out;
}

void Poly::AtLeast(const Poly& other) {
  for (const auto& [power, c] : other.coef) coef[power] = std::max(coef[power], c);
  tri = std::max(tri, other.tri);
  for (const auto& [key, c] : other.clamped) clamped[key] = std::max(clamped[key], c);
}

namespace {

// The terms of a Poly: the powers of n, highest first, then the triangular and the clamped
// terms; `min` spells min(n, K).
std::string PolyTerms(const Poly& poly, const std::string& n,
                      const std::function<std::string(std::int64_t)>& min) {
  std::string out;
  auto add = [&](const std::string& term) { out += (out.empty() ? "" : " + ") + term; };
  auto term = [&](std::int64_t c, int power, const std::string& extra) {
    std::string t = (power == 0 && extra.empty()) || c != 1 ? std::to_string(c) : "";
    for (int p = 0; p < power; ++p) t += (t.empty() ? "" : " * ") + n;
    if (!extra.empty()) t += (t.empty() ? "" : " * ") + extra;
    add(t);
  };
  for (auto it = poly.coef.rbegin(); it != poly.coef.rend(); ++it) {
    const auto [power, c] = *it;
    if (c != 0) term(c, power, "");
  }
  if (poly.tri != 0) {
    const std::string t = fmt::format("({0} * ({0} + 1) / 2)", n);
    add(poly.tri == 1 ? t : fmt::format("{} * {}", poly.tri, t));
  }
  for (auto it = poly.clamped.rbegin(); it != poly.clamped.rend(); ++it) {
    const auto [key, c] = *it;
    if (c != 0) term(c, key.first, min(key.second));
  }
  return out.empty() ? "0" : out;
}

}  // namespace

std::string Poly::Cpp(const std::string& n) const {
  return PolyTerms(*this, n,
                   [&](std::int64_t k) { return fmt::format("({0} < {1} ? {0} : {1})", n, k); });
}

std::string Poly::Text() const {
  return PolyTerms(*this, "n", [](std::int64_t k) { return fmt::format("min(n, {})", k); });
}

bool Poly::IsConstant() const {
  if (tri != 0) return false;
  for (const auto& [power, c] : coef) {
    if (power > 0 && c != 0) return false;
  }
  for (const auto& [key, c] : clamped) {
    if (c != 0) return false;
  }
  return true;
}

long double Poly::At(long double n) const {
  long double v = static_cast<long double>(tri) * n * (n + 1) / 2;
  for (const auto& [power, c] : coef) v += static_cast<long double>(c) * std::pow(n, power);
  for (const auto& [key, c] : clamped) {
    v += static_cast<long double>(c) * std::pow(n, key.first) *
         std::min(n, static_cast<long double>(key.second));
  }
  return v;
}

std::string SoftBound::Text() const {
  std::string out;
  auto term = [&](double c, const char* what) {
    if (c == 0) return;
    std::string coefficient = c == 1 ? "" : fmt::format("{} ", c);
    out += (out.empty() ? "" : " + ") + coefficient + what;
  };
  term(ln2, "ln 2");
  term(lnn, "ln N");
  term(nln2, "N ln 2");
  if (constant != 0) out += (out.empty() ? "" : " + ") + fmt::format("{:.6g}", constant);
  return out.empty() ? "0" : out;
}

FormulaOp MirrorOp(FormulaOp op) { return IsPast(op) ? TimeMirrorOp(op) : op; }

std::vector<NodeId> StatementOperands(const Model& model, const FormulaPlan& plan, NodeId id) {
  if (auto r = plan.loops.by_root.find(id); r != plan.loops.by_root.end()) {
    return r->second.deps;  // a loop: what it reads besides the state row
  }
  if (auto f = plan.mul_add.find(id); f != plan.mul_add.end()) {
    return {f->second.x, f->second.y, f->second.c};
  }
  const ScalarNode& n = model.arith.node(id);
  std::vector<NodeId> c;
  const int arity = Arity(n.op);
  if (arity > 0) c.push_back(n.a);
  if (arity > 1) c.push_back(n.b);
  return c;
}

namespace {

class Lowering {
 public:
  Lowering(const Model& model, const FormulaDef& def, std::vector<PrePass> pre = {},
           bool value_kernels = false)
      : model_(model), value_kernels_(value_kernels) {
    plan_.def = &def;
    std::vector<bool> pre_evaluated(model.formulas.nodes().size(), false);
    std::vector<bool> per_column = pre_evaluated;
    for (const PrePass& p : pre) {
      pre_evaluated[p.node] = true;
      per_column[p.node] = p.per_column;
    }
    plan_.kernel = PlanKernel(model, def.root, pre_evaluated, per_column);
    plan_.pre = std::move(pre);
    plan_.graph = model.formulas.nodes();
    for (FormulaNode& n : plan_.graph) n.op = MirrorOp(n.op);
    std::vector<NodeId> margins;
    for (NodeId j : plan_.kernel.atoms) margins.push_back(model.atoms[j].margin);
    plan_.loops = PlanVectorLoops(model.arith, plan_.kernel.scalars, margins);
    plan_.kernel.scalars = plan_.loops.scalars;  // the reductions' terms are in their loops
    plan_.nodes.resize(model.formulas.nodes().size());
    plan_.rho_inf = std::isinf(model.rho_max);
    plan_.linear = plan_.kernel.kind == KernelClass::kLinear;
  }

  FormulaPlan Run() {
    PlanHorizon();
    PlanPasses();
    for (NodeId id : plan_.kernel.nodes) PlanNode(id);
    plan_.stack_buffers =
        plan_.linear && plan_.buffer_doubles <= kMaxStackBuffer && !plan_.has_forward();
    if (plan_.linear) {
      for (NodeId id : plan_.kernel.nodes) PlanBufferSize(id);
    }
    if (plan_.linear) PlanNanFlag();
    for (NodeId id : plan_.kernel.nodes) PlanCost(id);
    PlanSweepFlags();
    PlanMulAdd();
    PlanLoopInputs();
    PlanSqrtSplit();
    PlanBlocks();
    plan_.args = PlanArgumentSweep(model_, plan_);
    PlanStep();
    plan_.top = PlanTopLayer(plan_);
    PlanMemory();
    PlanPrePasses();
    PlanGradMemory();
    plan_.bound = Bound(plan_.kernel.root);
    return std::move(plan_);
  }

 private:
  // The back end's view of node `id` (past operators as their mirrors).
  const FormulaNode& Node(NodeId id) const { return plan_.graph[id]; }
  // The number of time loops that compute node `id`.
  int Loops(NodeId id) const {
    int count = 0;
    for (const TimePass& pass : plan_.passes) count += pass.in[id] ? 1 : 0;
    return count;
  }

  // The horizon of the root, from those of the nodes it reaches (children first).
  void PlanHorizon() {
    std::vector<std::int64_t> h(model_.formulas.nodes().size(), 0);
    for (NodeId id : plan_.kernel.nodes) h[id] = NodeHorizon(model_.formulas.node(id), h);
    plan_.horizon = h[plan_.kernel.root];
  }

  // The time loops (docs/codegen.md, "Past-time operators"). In the linear class every node
  // has one value per time step, so the operators run in loops over the steps: the future ones
  // in backward loops, the past ones in forward loops (their mirrors, in mirrored time). A
  // node's depth counts the loops after its own: the root's operators are at depth 0 (the
  // sweep), a past operator at the first odd depth at or below its parents', a future one at
  // the first even one; a connective takes the depth of its least deep operand (the one whose
  // loop runs last), so that it runs as early as it can. State formulas run in every loop
  // that reads them. The loops run deepest first; a node read by a loop other than its own is
  // stored.
  void PlanPasses() {
    const std::size_t size = plan_.graph.size();
    const NodeId root = plan_.kernel.root;
    const auto& nodes = plan_.kernel.nodes;
    plan_.pass_of.assign(size, -1);
    if (!plan_.linear || !plan_.kernel.past_unsupported.empty()) {
      TimePass sweep;
      sweep.in.assign(size, false);
      for (NodeId id : nodes) sweep.in[id] = true;
      plan_.passes.push_back(std::move(sweep));
      for (NodeId id : nodes) plan_.pass_of[id] = 0;
      return;
    }
    const auto& fnodes = model_.formulas.nodes();
    auto operands = [&](const FormulaNode& n) {
      std::vector<NodeId> out;
      if (!IsLeaf(n.op)) out.push_back(n.a);
      if (IsBinary(n.op)) out.push_back(n.b);
      return out;
    };
    std::vector<int> depth(size, -1), need(size, -1);
    need[root] = 0;
    for (auto it = nodes.rbegin(); it != nodes.rend(); ++it) {  // parents first
      const FormulaNode& n = fnodes[*it];
      if (!n.temporal) continue;
      int d = need[*it];
      if (IsPast(n.op) && d % 2 == 0) ++d;
      if (IsFuture(n.op) && d % 2 == 1) ++d;
      depth[*it] = d;
      for (NodeId c : operands(n)) need[c] = std::max(need[c], d);
    }
    for (NodeId id : nodes) {  // children first: connectives as early as their operands allow
      const FormulaNode& n = fnodes[id];
      if (!n.temporal || IsPast(n.op) || IsFuture(n.op)) continue;
      int d = -1;
      for (NodeId c : operands(n)) {
        if (depth[c] >= 0) d = d < 0 ? depth[c] : std::min(d, depth[c]);
      }
      depth[id] = d;
    }
    const int deepest = *std::max_element(depth.begin(), depth.end());
    const int count = std::max(deepest, 0) + 1;
    plan_.passes.resize(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k) {
      TimePass& pass = plan_.passes[static_cast<std::size_t>(k)];
      pass.forward = (count - 1 - k) % 2 == 1;
      pass.in.assign(size, false);
    }
    // Loop k runs the nodes of depth count - 1 - k, and the state formulas they read.
    std::vector<bool> read(size, false);  // by a loop other than its own, or the root
    read[root] = depth[root] > 0;
    if (depth[root] < 0) plan_.passes.back().in[root] = true;   // a state formula
    for (auto it = nodes.rbegin(); it != nodes.rend(); ++it) {  // parents first
      const NodeId id = *it;
      if (depth[id] >= 0) {
        plan_.pass_of[id] = count - 1 - depth[id];
        plan_.passes[static_cast<std::size_t>(plan_.pass_of[id])].in[id] = true;
      }
      for (NodeId c : operands(fnodes[id])) {
        for (TimePass& pass : plan_.passes) {
          if (pass.in[id] && depth[c] < 0) pass.in[c] = true;
        }
        if (depth[c] >= 0 && depth[c] != depth[id]) read[c] = true;
      }
    }
    for (int k = 0; k < count; ++k) {
      for (NodeId id : nodes) {
        if (plan_.pass_of[id] == k && read[id]) {
          plan_.passes[static_cast<std::size_t>(k)].stored.push_back(id);
          plan_.stored.push_back(id);
        }
      }
    }
  }

  // The atoms and scalars each loop computes: with several loops, the atoms its nodes read
  // and the scalar statements they need (through the mul_adds
  // and the wide loops, as printed).
  void PlanLoopInputs() {
    const auto& snodes = model_.arith.nodes();
    auto fill = [&](LoopInputs& in, const std::vector<bool>& atom) {
      in.scalar.assign(snodes.size(), !plan_.has_forward());  // one loop: everything
      in.reads_state = !plan_.has_forward() && plan_.kernel.reads_state;
      for (NodeId j : plan_.kernel.atoms) {
        if (!atom[j]) continue;
        in.atoms.push_back(j);
        in.scalar[model_.atoms[j].margin] = true;
      }
      if (!plan_.has_forward()) return;
      const auto& scalars = plan_.kernel.scalars;
      for (auto it = scalars.rbegin(); it != scalars.rend(); ++it) {  // parents first
        if (!in.scalar[*it] || plan_.folded[*it]) continue;
        for (NodeId c : StatementOperands(*it)) in.scalar[c] = true;
      }
      for (NodeId id : scalars) {
        if (!in.scalar[id] || plan_.folded[id]) continue;
        const auto r = plan_.loops.by_root.find(id);
        if (snodes[id].op == ScalarOp::kState ||
            (r != plan_.loops.by_root.end() && r->second.reads_state)) {
          in.reads_state = true;
        }
      }
    };
    for (TimePass& pass : plan_.passes) {
      std::vector<bool> atom(model_.atoms.size(), false);
      for (NodeId id : plan_.kernel.nodes) {
        const FormulaNode& n = Node(id);
        if (n.op == FormulaOp::kAtom && pass.in[id]) atom[n.a] = true;
      }
      fill(pass.inputs, atom);
    }
    // Each flagged atom is checked in the first loop that computes it; one checked at every
    // step but the last in the first backward one (its `i + 1 < n` is the sweep's time: such an
    // atom is read by a U/T of a backward loop, through Boolean operators only).
    for (NodeId j : plan_.flagged_atoms) {
      const bool but_last = std::find(plan_.flagged_but_last.begin(), plan_.flagged_but_last.end(),
                                      j) != plan_.flagged_but_last.end();
      for (TimePass& pass : plan_.passes) {
        const auto& atoms = pass.inputs.atoms;
        if ((but_last && pass.forward) || std::find(atoms.begin(), atoms.end(), j) == atoms.end()) {
          continue;
        }
        pass.flagged.push_back(j);
        break;
      }
    }
  }

  void PlanNode(NodeId id) {
    const FormulaNode& n = Node(id);
    NodePlan& p = plan_.nodes[id];
    p.id = id;
    if (!n.bounded) return;
    p.width = n.hi - n.lo + 1;
    const bool window = n.op == FormulaOp::kEventually || n.op == FormulaOp::kAlways;
    if (window) {
      p.window = p.width >= kVanHerkMinWidth ? WindowAlgo::kVanHerk : WindowAlgo::kScan;
    }
    if (p.window == WindowAlgo::kVanHerk) {
      // The block (W values and the identity), and for l > 0 a ring of l + 1 window values.
      p.buffer_doubles = p.width + 1 + (n.lo > 0 ? n.lo + 1 : 0);
    } else {
      p.buffer_doubles = (n.op == FormulaOp::kUntil ? 2 : 1) * (n.hi + 1);
    }
    plan_.buffer_doubles += p.buffer_doubles;
  }

  // Huge time bounds (docs/codegen.md): in a kernel whose buffers live in work memory, every
  // bounded node clamps its bounds to the trajectory's length n at run time, so that its
  // buffers hold min(bound, n) + 1 values and a step costs O(min(bound, n)) at most; F/G then
  // always use van Herk (O(1) per step, any width), whose block width is min(W, n) and whose
  // delay ring min(l, n) + 1. The windows [i + l, min(i + h, n - 1)] stay the same.
  void PlanBufferSize(NodeId id) {
    const FormulaNode& n = Node(id);
    NodePlan& p = plan_.nodes[id];
    if (!n.bounded) return;
    if (plan_.stack_buffers) {
      p.buffer_size.Add(0, p.buffer_doubles);
      return;
    }
    p.clamped = true;
    if (p.window != WindowAlgo::kNone) {
      p.window = WindowAlgo::kVanHerk;
      p.buffer_size.AddClamped(0, p.width, 1);  // the block, min(W, n) values and the identity
      p.buffer_size.Add(0, 1);
      if (n.lo > 0) {  // the ring, min(l, n) + 1 values
        p.buffer_size.AddClamped(0, n.lo, 1);
        p.buffer_size.Add(0, 1);
      }
    } else {  // U: buffers of p and q, min(h, n) + 1 values each
      p.buffer_size.AddClamped(0, n.hi, 2);
      p.buffer_size.Add(0, 2);
    }
  }

  // The sweep's NaN flag. The semantics' min and max propagate NaN, so rho(phi, 0, n-1) is NaN
  // exactly when some value it consumes is NaN. An atom that is consumed at every time step
  // (e.g. under an unbounded F or G of the root) can be checked once per step into a flag
  // instead, and every node built only from such atoms ("NaN-covered") can then use the plain
  // one-instruction min/max: while the flag is clear its values are never NaN, and when it is
  // set the result is NaN anyway. Uncovered nodes keep the propagating min/max.
  //
  // A second class: atoms consumed at every step but the last (the left operand of an
  // unbounded U/T consumed at step 0 or at every step, which the semantics never reads at
  // t' = n-1), checked only while `i + 1 < n`. Their value at the last step is not checked,
  // so it may be a NaN the flag does not see; they are flagged only when that value cannot
  // reach the result: `last_read` (the sweep's value of a node at step n-1 may reach the
  // result, for some n) must be false. Only Boolean operators pass it on, and only the left
  // operand of an unbounded U/T cuts it: its recurrence selects -inf at the last step (kept
  // for such a left operand even when the U/T is covered, NodePlan::nan_at_last).
  void PlanNanFlag() {
    const std::size_t size = model_.formulas.nodes().size();
    // For the value kernels of a formula of finite horizon H (which read the rows 0..min(n-1,
    // H) only, so n - 1 <= H): consumed at every step 0 .. upto[id] (-1: not known to be).
    // The root is consumed at step 0, a connective passes its own on, and F[0,h] / G[0,h]
    // consumed at 0 .. u consume their operand at 0 .. u + h. An atom with upto >= H is
    // consumed at every row the kernel reads: NaN-checked, as one consumed at every step.
    const bool ranges = value_kernels_ && HasOwnValuePlan(plan_);
    std::vector<std::int64_t> upto(size, -1);
    if (ranges) upto[plan_.kernel.root] = 0;
    std::vector<bool> at_zero(size, false);    // consumed at step 0 of the window [0, n-1]
    std::vector<bool> always(size, false);     // consumed at every step 0 .. n-1
    std::vector<bool> but_last(size, false);   // consumed at every step 0 .. n-2
    std::vector<bool> last_read(size, false);  // its value at step n-1 may reach the result
    const auto& nodes = plan_.kernel.nodes;
    at_zero[plan_.kernel.root] = true;
    last_read[plan_.kernel.root] = true;                        // n = 1: step 0 is the last step
    for (auto it = nodes.rbegin(); it != nodes.rend(); ++it) {  // parents first
      const FormulaNode& n = Node(*it);
      const bool zero = at_zero[*it];
      const bool all = always[*it];
      const bool most = but_last[*it];
      const bool last = last_read[*it];
      auto pass = [&](NodeId child, bool z, bool a, bool b, bool l) {
        if (z) at_zero[child] = true;
        if (a) always[child] = true;
        if (a || b) but_last[child] = true;
        if (l) last_read[child] = true;
      };
      // The forward loops' nodes (their future mirrors, in mirrored time): only "at every
      // step" carries over, as for the sweep's operators (an O consumed at every step
      // consumes its operand at every step, ...). Their operands may be read at the last
      // step (so no atom below them is checked only before it).
      if (plan_.pass_of[*it] >= 0 &&
          plan_.passes[static_cast<std::size_t>(plan_.pass_of[*it])].forward) {
        const bool unbounded = !n.bounded;
        switch (n.op) {
          case FormulaOp::kNot:
          case FormulaOp::kAnd:
          case FormulaOp::kOr:
          case FormulaOp::kImplies:
            pass(n.a, false, all, false, true);
            if (IsBinary(n.op)) pass(n.b, false, all, false, true);
            break;
          case FormulaOp::kEventually:  // O, H
          case FormulaOp::kAlways:
            pass(n.a, false, all && (unbounded || n.lo == 0), false, true);
            break;
          case FormulaOp::kThen:  // T's mirror: both operands at some rows
            pass(n.b, false, false, false, true);
            pass(n.a, false, false, false, true);
            break;
          case FormulaOp::kUntil:  // S: the right operand as O's; the left one not at row 0
            pass(n.b, false, all && (unbounded || n.lo == 0), false, true);
            pass(n.a, false, false, false, true);
            break;
          default:  // Y: the operand one row earlier, never at row n-1
            pass(n.a, false, false, false, true);
            break;
        }
        continue;
      }
      const std::int64_t u = upto[*it];
      switch (n.op) {
        case FormulaOp::kNot:
        case FormulaOp::kAnd:
        case FormulaOp::kOr:
        case FormulaOp::kImplies:
          pass(n.a, zero, all, most, last);
          if (IsBinary(n.op)) pass(n.b, zero, all, most, last);
          upto[n.a] = std::max(upto[n.a], u);
          if (IsBinary(n.op)) upto[n.b] = std::max(upto[n.b], u);
          break;
        case FormulaOp::kEventually:
        case FormulaOp::kAlways:
          // Unbounded at step t: the operand at t .. n-1. Bounded [l, h]: at t+l .. t+h.
          if (!n.bounded) {
            pass(n.a, zero || all, zero || all, false, true);
          } else {
            pass(n.a, n.lo == 0 && zero, n.lo == 0 && all, false, true);
            if (u >= 0 && n.lo == 0) upto[n.a] = std::max(upto[n.a], HorizonSum(u, n.hi));
          }
          break;
        case FormulaOp::kUntil:
        case FormulaOp::kThen:
          // The right operand at t' in the window; the left one at t'' in [t, t'), never at the
          // last step. Unbounded and consumed at step 0 (or at every step, or at every step but
          // the last, which for n >= 2 includes step 0): the left operand at 0 .. n-2.
          if (!n.bounded) {
            pass(n.b, zero || all, zero || all, most, true);
            pass(n.a, false, false, zero || all || most, false);
          } else {
            pass(n.b, n.lo == 0 && zero, n.lo == 0 && all, false, true);
            pass(n.a, false, false, false, true);
          }
          break;
        case FormulaOp::kNext:  // the operand one step later, never at step 0
          pass(n.a, false, false, false, true);
          break;
        default:
          break;
      }
    }
    for (NodeId id : nodes) {  // children first
      const FormulaNode& n = Node(id);
      NodePlan& p = plan_.nodes[id];
      switch (n.op) {
        case FormulaOp::kTrue:
        case FormulaOp::kFalse:
          p.covered = true;
          break;
        case FormulaOp::kAtom:
          if (always[id] || (ranges && upto[id] >= plan_.horizon)) {
            p.covered = true;
            plan_.flagged_atoms.push_back(n.a);
          } else if (but_last[id] && !last_read[id]) {
            p.covered = true;
            p.nan_at_last = true;
            plan_.flagged_atoms.push_back(n.a);
            plan_.flagged_but_last.push_back(n.a);
          }
          break;
        default: {
          const NodePlan& a = plan_.nodes[n.a];
          const NodePlan* b = IsBinary(n.op) ? &plan_.nodes[n.b] : nullptr;
          p.covered = a.covered && (b == nullptr || b->covered);
          // An unbounded U/T selects -inf at the last step instead of reading its left operand.
          const bool cut = !n.bounded && (n.op == FormulaOp::kUntil || n.op == FormulaOp::kThen);
          p.nan_at_last = (!cut && a.nan_at_last) || (b != nullptr && b->nan_at_last);
          break;
        }
      }
    }
  }

  // What one step of node `id`'s recurrence costs as the sweep emits it. A van Herk window's
  // run and block end (each done in W - 1 of W steps) count 1 each.
  void PlanCost(NodeId id) {
    const FormulaNode& n = Node(id);
    NodePlan& p = plan_.nodes[id];
    StepCost& c = p.cost;
    // Figures that grow with the bounds are only used for bounds small enough for the stack;
    // clamped ones (and huge ones of the column evaluation) count as clamped (no int overflow).
    const bool huge = p.clamped || (!plan_.linear && n.bounded && n.hi > kMaxStackBuffer);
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
        } else if (huge) {  // the buffers are in work memory; the run is state
          c.minmax += 3;
          ++c.state_doubles;
        } else if (p.window == WindowAlgo::kVanHerk) {
          c.minmax += 3;
          c.state_doubles += width + 2 + (lo > 0 ? lo + 1 : 0);
        } else {
          c.minmax += hi - lo;
          c.state_doubles += hi + 1;
        }
        break;
      case FormulaOp::kUntil:
        if (!n.bounded) {
          c.minmax += plan_.rho_inf ? 2 : 4;
          ++c.state_doubles;
        } else if (huge) {
          // 3 per k in [min(l, n), min(h, n)] and the run's min(l, n) - 1: at most
          // 3 * min(h, n) + min(l, n) + 2, in work memory.
          plan_.clamped_minmax.AddClamped(0, n.hi, 3);
          plan_.clamped_minmax.AddClamped(0, n.lo, 1);
          plan_.clamped_minmax.Add(0, 2);
        } else {
          c.minmax += 3 * width + lo - 1;
          c.state_doubles += 2 * (hi + 1);
        }
        break;
      case FormulaOp::kThen:
        c.minmax += p.covered && plan_.rho_inf ? 3 : 5;
        c.state_doubles += 2;
        break;
      default:
        break;
    }
    // The generic evaluation performs the same min/max; the bounded U's first window term
    // (k == 0) is counted although its select skips it.
    p.tape_per_step = c.minmax + (n.op == FormulaOp::kUntil && n.bounded ? 1 : 0);
    if (p.clamped && n.op == FormulaOp::kUntil) p.tape_per_step = 0;  // see PlanMemory
  }

  void PlanSweepFlags() {
    for (NodeId id : plan_.kernel.nodes) {
      const FormulaNode& n = Node(id);
      if (n.bounded && (n.op == FormulaOp::kUntil || (!plan_.rho_inf && n.lo > 0))) {
        plan_.passes[static_cast<std::size_t>(plan_.pass_of[id])].needs_rem = true;
      }
    }
  }

  // Products and sums. Under GCC's default -ffp-contract=fast the C++ compiler fuses a product
  // that feeds a sum into one FMA instruction wherever it can prove every use of the product is
  // a sum, and that proof differs between the single kernel, the batch kernel's lane loops
  // (split around the square roots) and the monitor, so their values differed in the last bit.
  // Every sum with a product operand is therefore emitted as detail::mul_add(x, y, c), an
  // explicit std::fma where the target has FMA instructions (and x * y + c, which cannot be
  // contracted, where it has none): no sum is left with a product operand to contract, and
  // every kernel kind of the header computes the same bits. When both operands are products,
  // the right one is fused. A product that only mul_adds use is not emitted.
  void PlanMulAdd() {
    const ScalarGraph& g = model_.arith;
    const auto& snodes = g.nodes();
    auto is = [&](NodeId operand, double v) {  // as the printer's identities (derivative.cc)
      return g.IsConst(operand) && g.ConstValue(operand) == v &&
             std::signbit(g.ConstValue(operand)) == std::signbit(v);
    };
    // x * y (not x * 1.0, which prints as x), x * x, or -(x * y).
    struct Product {
      bool is = false;
      NodeId x = 0, y = 0, mul = 0;
      bool neg = false;
    };
    auto product = [&](NodeId id) {
      Product p;
      NodeId m = id;
      if (snodes[id].op == ScalarOp::kNeg) {
        m = snodes[id].a;
        p.neg = true;
      }
      if (plan_.loops.by_root.count(m) > 0) return p;  // a wide reduction's loop
      const ScalarNode& n = snodes[m];
      if (n.op == ScalarOp::kMul && !is(n.b, 1.0)) {
        p = {true, n.a, n.b, m, p.neg};
      } else if (n.op == ScalarOp::kSquare) {
        p = {true, n.a, n.a, m, p.neg};
      }
      return p;
    };
    std::vector<int> uses(snodes.size(), 0), fused_uses(snodes.size(), 0);
    for (NodeId id : plan_.kernel.scalars) {
      if (auto r = plan_.loops.by_root.find(id); r != plan_.loops.by_root.end()) {
        for (NodeId d : r->second.deps) ++uses[d];
        continue;
      }
      const ScalarNode& n = snodes[id];
      const int arity = Arity(n.op);
      if (arity > 0) ++uses[n.a];
      if (arity > 1) ++uses[n.b];
      const bool sum = n.op == ScalarOp::kAdd || n.op == ScalarOp::kSub;
      if (!sum || (n.op == ScalarOp::kSub && is(n.b, 0.0)) ||
          (n.op == ScalarOp::kAdd && is(n.b, -0.0))) {
        continue;
      }
      const Product right = product(n.b), left = product(n.a);
      const Product& p = right.is ? right : left;
      if (!p.is) continue;
      MulAdd f;
      f.x = p.x;
      f.y = p.y;
      if (right.is) {  // a + p, a - p
        f.c = n.a;
        f.neg_x = p.neg != (n.op == ScalarOp::kSub);
      } else {  // p + b, p - b
        f.c = n.b;
        f.neg_x = p.neg;
        f.neg_c = n.op == ScalarOp::kSub;
      }
      plan_.mul_add[id] = f;
      ++fused_uses[right.is ? n.b : n.a];
    }
    for (NodeId j : plan_.kernel.atoms) ++uses[model_.atoms[j].margin];
    // Products (and negated products) whose every use is fused are not emitted; a negated
    // product that is not emitted does not use its product (parents come first here).
    plan_.folded.assign(snodes.size(), false);
    for (auto it = plan_.kernel.scalars.rbegin(); it != plan_.kernel.scalars.rend(); ++it) {
      const NodeId id = *it;  // parents first
      if (uses[id] != fused_uses[id] || !product(id).is) continue;
      plan_.folded[id] = true;
      if (snodes[id].op == ScalarOp::kNeg) {
        --uses[snodes[id].a];
      }
    }
  }

  std::vector<NodeId> StatementOperands(NodeId id) const {
    return ::tltl::StatementOperands(model_, plan_, id);
  }

  // The batch step in three parts, so that its square roots run on whole vectors of lanes
  // (detail::sqrt_lanes) even where std::sqrt does not vectorize: a lane loop with the
  // arithmetic before any square root, which leaves each root's argument (and every value
  // needed later) in an array of lanes; the roots, in place; a lane loop with the rest.
  // Possible when no square root depends on another one.
  void PlanSqrtSplit() {
    SqrtSplit& split = plan_.split;
    const auto& snodes = model_.arith.nodes();
    split.after.assign(snodes.size(), false);
    std::vector<bool> used_after(snodes.size(), false);
    auto children = [&](NodeId id) { return StatementOperands(id); };
    for (NodeId id : plan_.kernel.scalars) {  // children first
      if (plan_.folded[id]) continue;         // not emitted
      const ScalarNode& n = snodes[id];
      bool depends = false;
      for (NodeId c : children(id)) depends = depends || split.after[c];
      if (n.op == ScalarOp::kSqrt) {
        if (depends) return;  // a root of a root: no split
        split.roots.push_back(id);
        split.after[id] = true;
        if (snodes[n.a].op == ScalarOp::kState) split.reads_state_before = true;
        continue;
      }
      split.after[id] = depends;
      if (auto r = plan_.loops.by_root.find(id); r != plan_.loops.by_root.end()) {
        if (r->second.reads_state)
          (depends ? split.reads_state_after : split.reads_state_before) = true;
      }
      for (NodeId c : children(id)) {
        const bool state = snodes[c].op == ScalarOp::kState;
        if (depends) {
          if (state) split.reads_state_after = true;
          used_after[c] = true;
        } else if (state) {
          split.reads_state_before = true;
        }
      }
    }
    if (split.roots.empty()) return;
    for (NodeId j : plan_.kernel.atoms) {
      const NodeId m = model_.atoms[j].margin;
      used_after[m] = true;
      if (snodes[m].op == ScalarOp::kState) split.reads_state_after = true;
    }
    for (NodeId id : plan_.kernel.scalars) {
      if (used_after[id] && !split.after[id] && snodes[id].op != ScalarOp::kState) {
        split.carried.push_back(id);
      }
    }
    split.used = true;
  }

  // The single sweep's atoms in blocks of kBlockSteps steps (docs/codegen.md, "Atoms in
  // blocks"). The atoms do not depend on the sweep's state, so for a linear formula whose
  // atoms take square roots (none of another root: the batch kernel's split) a block of them
  // is computed first, in loops without a loop-carried dependence that vectorize (the split
  // over steps instead of lanes), and the sweep reads them from the block buffers, which hold
  // two blocks (the current one and the one computed ahead). Not past kMaxBlockDoubles of
  // buffers.
  void PlanBlocks() {
    // (With several loops the sweep computes only its own atoms, one step at a time.)
    if (!plan_.linear || !plan_.split.used || plan_.has_forward()) return;
    const std::int64_t arrays = static_cast<std::int64_t>(
        plan_.kernel.atoms.size() + plan_.split.roots.size() + plan_.split.carried.size());
    if (2 * arrays * kBlockSteps > kMaxBlockDoubles) return;
    plan_.block_steps = kBlockSteps;
  }

  void PlanStep() {
    StepCost c = plan_.kernel.cost;
    for (NodeId id : plan_.kernel.nodes) {
      const StepCost& n = plan_.nodes[id].cost;
      // A state formula several time loops read is computed in each.
      const int times = Loops(id);
      c.sqrt += times * n.sqrt;
      c.minmax += times * n.minmax;
      c.addsub += times * n.addsub;
      c.muldiv += times * n.muldiv;
      c.transcendental += times * n.transcendental;
      c.state_doubles += n.state_doubles;
    }
    if (!plan_.flagged_atoms.empty()) ++c.state_doubles;  // nan_seen
    plan_.step = c;
  }

  bool NeedsMatrix(NodeId id) const {
    const FormulaNode& n = Node(id);
    if (n.op != FormulaOp::kUntil && n.op != FormulaOp::kThen) return false;
    if (IsPast(model_.formulas.node(id).op)) return false;  // S: RecurrenceEmitter::PastStep
    if (plan_.kernel.left_safe[n.a]) return false;
    return n.bounded || !plan_.kernel.window_independent[n.b];
  }

  // Work memory, and the generic evaluation's operation count (its tape's length).
  void PlanMemory() {
    if (plan_.linear) {
      std::int64_t per_step = 0;
      for (NodeId id : plan_.kernel.nodes) {
        const NodePlan& p = plan_.nodes[id];
        // A state formula several time loops read is computed (and taped) in each.
        per_step += p.tape_per_step * Loops(id);
        if (!plan_.stack_buffers) {
          plan_.work_doubles.AddScaled(p.buffer_size, 1);
          plan_.eval_doubles.AddScaled(p.buffer_size, 2);
        }
        if (p.clamped && Node(id).op == FormulaOp::kUntil) {
          // The clamped U's scan: at most 3 * (min(h, n) + 1) + min(l, n) per step.
          const FormulaNode& n = Node(id);
          plan_.tape_ops.AddClamped(1, n.hi, 3);
          plan_.tape_ops.AddClamped(1, n.lo, 1);
          plan_.tape_ops.Add(1, 3);
        }
      }
      plan_.tape_ops.Add(1, per_step);
      // The stored values of the loops before the sweep: n per stored node.
      const auto stored = static_cast<std::int64_t>(plan_.stored.size());
      plan_.work_doubles.Add(1, stored);
      plan_.eval_doubles.Add(1, 2 * stored);
      return;
    }
    const auto& safe = plan_.kernel.left_safe;
    const auto& independent = plan_.kernel.window_independent;
    for (NodeId id : plan_.kernel.nodes) {
      const FormulaNode& n = Node(id);
      if (n.op == FormulaOp::kTrue || n.op == FormulaOp::kFalse) continue;
      plan_.column_arrays.push_back(id);
      plan_.nodes[id].needs_matrix = NeedsMatrix(id);
      if (plan_.nodes[id].needs_matrix) plan_.column_matrices.push_back(id);
      Poly& ops = plan_.tape_ops;
      const bool binary_bool =
          n.op == FormulaOp::kAnd || n.op == FormulaOp::kOr || n.op == FormulaOp::kImplies;
      // A past operator's value at a step (RecurrenceEmitter::PastStep; S is its mirror U
      // here, O F, H G, T's mirror T), once per step (window-independent) or per column and
      // step.
      auto past_ops = [&](int power) {
        const bool huge = n.bounded && n.hi > kMaxStackBuffer;  // loops clamped to the step
        if (n.op == FormulaOp::kEventually || n.op == FormulaOp::kAlways) {
          if (!n.bounded) {
            ops.Add(power, 1);
          } else if (huge) {
            ops.AddClamped(power, n.hi - n.lo, 1);
          } else {
            ops.Add(power, n.hi - n.lo);
          }
        } else if (n.op == FormulaOp::kThen) {
          ops.Add(power, 5);
        } else if (n.op == FormulaOp::kUntil && !n.bounded) {
          ops.Add(power, plan_.rho_inf ? 2 : 4);
        } else if (n.op == FormulaOp::kUntil && huge) {
          ops.AddClamped(power, n.lo, 1);
          ops.AddClamped(power, n.hi - n.lo + 1, 3);
        } else if (n.op == FormulaOp::kUntil) {
          ops.Add(power, n.lo + 3 * (n.hi - n.lo + 1));
        }
      };
      const bool past = IsPast(model_.formulas.node(id).op);
      if (independent[id]) {
        if (binary_bool) ops.Add(1, 1);
        if (past) past_ops(1);
        continue;
      }
      if (past) {
        past_ops(2);
        continue;
      }
      switch (n.op) {  // per window end e and start a (n^2), and inner loops
        case FormulaOp::kAnd:
        case FormulaOp::kOr:
        case FormulaOp::kImplies:
          ops.Add(2, 1);
          break;
        case FormulaOp::kEventually:
        case FormulaOp::kAlways:
          // Per (e, a): min(h - l, n) at most. Wide windows count min(n, h - l) (huge bounds).
          if (n.bounded && n.hi - n.lo > kMaxStackBuffer) {
            ops.AddClamped(2, n.hi - n.lo, 1);
          } else {
            ops.Add(2, n.bounded ? std::max<std::int64_t>(n.hi - n.lo, 1) : 1);
          }
          break;
        case FormulaOp::kUntil:
        case FormulaOp::kThen:
          if (plan_.nodes[id].needs_matrix) {
            ops.Add(2, 2);
            ops.Add(3, 2);
          } else if (safe[n.a] && !n.bounded) {
            ops.Add(2, n.op == FormulaOp::kThen ? 5 : (plan_.rho_inf ? 2 : 4));
          } else if (safe[n.a] && n.hi > kMaxStackBuffer) {  // huge bounds: clamped to n
            ops.AddClamped(2, n.lo, 1);
            ops.AddClamped(2, n.hi - n.lo + 1, 3);
            ops.Add(2, 1);
          } else if (safe[n.a]) {
            ops.Add(2, std::max<std::int64_t>(n.lo, 1) + 3 * (n.hi - n.lo + 1));
          } else {
            ops.Add(1, 1);
            ops.Add(2, 3);
          }
          break;
        default:
          break;
      }
    }
    const auto arrays = static_cast<std::int64_t>(plan_.column_arrays.size());
    const auto matrices = static_cast<std::int64_t>(plan_.column_matrices.size());
    plan_.work_doubles.Add(1, arrays);
    plan_.work_doubles.tri = matrices;
    plan_.eval_doubles.Add(1, 2 * arrays);
    plan_.eval_doubles.tri = 2 * matrices;
  }

  // The pre-passes (lower.h, PrePass): the array each fills; their work memory after the main
  // evaluation's (one region, the largest any of them needs: they run one after the other);
  // their tape operations after the main evaluation's.
  void PlanPrePasses() {
    if (plan_.pre.empty()) return;
    plan_.pre_work = plan_.work_doubles;
    plan_.pre_eval = plan_.eval_doubles;
    Poly work, eval;
    for (PrePass& p : plan_.pre) {
      const auto& arrays = plan_.column_arrays;
      p.array = static_cast<std::size_t>(std::find(arrays.begin(), arrays.end(), p.node) -
                                         arrays.begin());
      work.AtLeast(p.plan->work_doubles);
      eval.AtLeast(p.plan->eval_doubles);
      // (Once per window end: n evaluations on at most n rows.)
      plan_.tape_ops.AddScaled(p.per_column ? p.plan->tape_ops.TimesN() : p.plan->tape_ops, 1);
      plan_.pre_reads_end =
          plan_.pre_reads_end || (!p.per_column && model_.formulas.node(p.node).future);
      // (The banner's class: the pre-passes' too, and cubic for one per window end.)
      plan_.kernel.kind = std::max({plan_.kernel.kind, p.plan->kernel.kind,
                                    p.per_column ? KernelClass::kCubic : plan_.kernel.kind});
    }
    plan_.work_doubles.AddScaled(work, 1);
    plan_.eval_doubles.AddScaled(eval, 1);
  }

  // The gradient kernels' work: the evaluation's, 5 doubles per tape operation (4 on the
  // tape, 1 adjoint), 1 + n * atoms adjoints of the atom values.
  void PlanGradMemory() {
    Poly& g = plan_.grad_doubles;
    g = plan_.eval_doubles;
    g.AddScaled(plan_.tape_ops, 5);
    g.Add(0, 1);
    g.Add(1, static_cast<std::int64_t>(plan_.kernel.atoms.size()));
    // The largest n whose sizes in bytes stay below 2^63 (binary search; the sizes grow in n).
    const long double limit = 0x1p63L / 8;
    auto fits = [&](long double n) {
      return plan_.work_doubles.At(n) < limit && plan_.grad_doubles.At(n) < limit;
    };
    std::uint64_t lo = 1, hi = std::uint64_t{1} << 62;
    while (lo < hi) {
      const std::uint64_t mid = lo + (hi - lo + 1) / 2;
      if (fits(static_cast<long double>(mid))) {
        lo = mid;
      } else {
        hi = mid - 1;
      }
    }
    plan_.max_n = lo;
  }

  SoftBound Bound(NodeId id) {
    auto it = bounds_.find(id);
    if (it != bounds_.end()) return it->second;
    const FormulaNode& n = Node(id);
    auto max = [](const SoftBound& x, const SoftBound& y) {
      return SoftBound{std::max(x.ln2, y.ln2), std::max(x.lnn, y.lnn), std::max(x.nln2, y.nln2),
                       std::max(x.constant, y.constant)};
    };
    SoftBound b;
    switch (n.op) {
      case FormulaOp::kTrue:
      case FormulaOp::kFalse:
      case FormulaOp::kAtom:
        break;
      case FormulaOp::kNot:
      case FormulaOp::kNext:
      case FormulaOp::kPrevious:  // (the graph has the mirrors; the same bounds)
        b = Bound(n.a);
        break;
      case FormulaOp::kAnd:
      case FormulaOp::kOr:
      case FormulaOp::kImplies:
        b = max(Bound(n.a), Bound(n.b));
        b.ln2 += 1;
        break;
      case FormulaOp::kEventually:
      case FormulaOp::kAlways:
      case FormulaOp::kOnce:
      case FormulaOp::kHistorically:
        b = Bound(n.a);
        if (n.bounded) {
          b.constant += std::log(static_cast<double>(n.hi - n.lo + 1));
        } else {
          b.lnn += 1;
        }
        break;
      case FormulaOp::kUntil:
      case FormulaOp::kThen:
      case FormulaOp::kSince:
      case FormulaOp::kSinceThen:
        b = max(Bound(n.a), Bound(n.b));
        b.nln2 += 2;
        b.ln2 += 1;
        break;
    }
    bounds_[id] = b;
    return b;
  }

  const Model& model_;
  const bool value_kernels_;  // the plan of NAME and NAME_batch only (LowerFormula)
  FormulaPlan plan_;
  std::map<NodeId, SoftBound> bounds_;
};

}  // namespace

namespace {

// How the kernels evaluate a formula (docs/codegen.md, "Past-time operators"): in its own
// time, or as its time mirror (`flip`: an S left operand reads before its window's start,
// which the mirror's column evaluation handles as a U left operand), and in either, after the
// pre-passes of some S nodes (`pre`, lower.h, PrePass). `why`: why not, when no way works.
struct Approach {
  struct Pre {
    NodeId node = 0;
    bool per_column = false;
    std::shared_ptr<const Approach> sub;  // how the pre-pass evaluates it (in the same time)
  };
  bool flip = false;
  std::vector<Pre> pre;
  std::string why;
};

// The spec and its time mirror (frame 1), each with the other as its mirror, and the
// approaches found so far by (frame, root).
class Approaches {
 public:
  explicit Approaches(const Model& model) : spec_(model) {}
  // The spec (frame 0) or its time mirror (frame 1, made when first asked for).
  const Model& In(int frame) { return frame == 0 ? spec_ : *mirror(); }
  const std::shared_ptr<const Model>& mirror() {
    if (mirror_ == nullptr) {
      auto mirror = std::make_shared<Model>(spec_);
      mirror->formulas = spec_.formulas.TimeMirror();
      mirror_ = std::move(mirror);
    }
    return mirror_;
  }

  // The approach for formula `root` of frame `frame`'s graph (`flip` relative to that frame).
  std::shared_ptr<const Approach> For(int frame, NodeId root) {
    const auto key = std::make_pair(frame, root);
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    auto out = std::make_shared<Approach>(Find(frame, root));
    memo_[key] = out;
    return out;
  }

 private:
  Approach Find(int frame, NodeId root) {
    Approach out;
    const std::string direct = PlanKernel(In(frame), root).past_unsupported;
    if (direct.empty()) return out;
    // The mirror's value at the last position is the column evaluation's (the linear sweep
    // gives position 0 only).
    const KernelPlan mirrored = PlanKernel(In(1 - frame), root);
    if (mirrored.past_unsupported.empty() && mirrored.kind != KernelClass::kLinear) {
      out.flip = true;
      return out;
    }
    // With pre-passes, in the formula's own time, else in mirrored time (where the mirror's S
    // nodes are the formula's U/T whose left operand reads ahead).
    for (int f : {frame, 1 - frame}) {
      out.pre = PreEvaluated(f, root);
      if (!out.pre.empty()) {
        out.flip = f != frame;
        return out;
      }
    }
    out.why = direct +
              ", and a `U`/`T` left operand reads past its window's end, and neither the formula "
              "nor its time mirror can evaluate its `S` sub-formulas beforehand";
    return out;
  }

  // The S nodes to pre-evaluate in formula `root` of frame `frame`, top-down: the outermost S
  // nodes other than the root whose left operand reads before its window's start, in the main
  // evaluation's reach, each with an approach of its own (and a column evaluation); once, or
  // once per window end where it reads a future value on windows that end before the
  // trajectory does (under a U/T left operand). Empty when the formula still has an S that no
  // kernel evaluates.
  std::vector<Approach::Pre> PreEvaluated(int frame, NodeId root) {
    const Model& model = In(frame);
    const auto& nodes = model.formulas.nodes();
    const KernelPlan all = PlanKernel(model, root);
    // own: reached by the main evaluation (not only through a pre-evaluated node); ends: read
    // on a window that ends before the trajectory's last row (under a U/T left operand).
    std::vector<bool> own(nodes.size(), false), ends(nodes.size(), false);
    std::vector<bool> pre(nodes.size(), false), per_column(nodes.size(), false);
    own[root] = true;
    std::vector<Approach::Pre> out;
    for (std::size_t k = nodes.size(); k-- > 0;) {
      const auto id = static_cast<NodeId>(k);
      const FormulaNode& n = nodes[id];
      if (!own[id] || IsLeaf(n.op)) continue;
      if (id != root && IsPast(n.op) && IsBinary(n.op) && !all.past_safe[n.a]) {
        std::shared_ptr<const Approach> sub = For(frame, id);
        if (sub->why.empty() && Planned(frame, id, *sub).kind != KernelClass::kLinear) {
          pre[id] = true;
          per_column[id] = n.future && ends[id];
          out.push_back({id, per_column[id], std::move(sub)});
          continue;
        }
      }
      own[n.a] = true;
      ends[n.a] = ends[n.a] || ends[id] || n.op == FormulaOp::kUntil || n.op == FormulaOp::kThen;
      if (IsBinary(n.op)) {
        own[n.b] = true;
        ends[n.b] = ends[n.b] || ends[id];
      }
    }
    if (out.empty()) return {};
    const KernelPlan main = PlanKernel(model, root, pre, per_column);
    if (!main.past_unsupported.empty() || main.kind == KernelClass::kLinear) return {};
    return out;
  }

  // The kernel plan of formula `root` of frame `frame` by `approach` (for its class).
  KernelPlan Planned(int frame, NodeId root, const Approach& approach) {
    const Model& model = In(approach.flip ? 1 - frame : frame);
    std::vector<bool> pre(model.formulas.nodes().size(), false), per_column = pre;
    for (const Approach::Pre& p : approach.pre) {
      pre[p.node] = true;
      per_column[p.node] = p.per_column;
    }
    return PlanKernel(model, root, pre, per_column);
  }

  const Model& spec_;
  std::shared_ptr<const Model> mirror_;
  std::map<std::pair<int, NodeId>, std::shared_ptr<const Approach>> memo_;
};

// The plan of formula `def` of frame `frame` by `approach`.
FormulaPlan LowerBy(Approaches& all, int frame, const FormulaDef& def, const Approach& approach,
                    bool value_kernels = false) {
  const int planned = approach.flip ? 1 - frame : frame;
  const Model& model = all.In(planned);
  std::vector<PrePass> pre;
  for (const Approach::Pre& p : approach.pre) {
    PrePass pass;
    pass.node = p.node;
    pass.per_column = p.per_column;
    auto sub = std::make_shared<FormulaDef>(def);
    sub->root = p.node;
    pass.plan = std::make_shared<const FormulaPlan>(LowerBy(all, planned, *sub, *p.sub));
    pass.def = std::move(sub);
    pre.push_back(std::move(pass));
  }
  // (A mirrored plan's horizon is not the formula's: the value kernels' ranges only unflipped.)
  FormulaPlan plan = Lowering(model, def, std::move(pre), value_kernels && !approach.flip).Run();
  if (approach.flip) {
    // rho(phi, 0, 0, n-1; s) = rho(mirror, n-1, 0, n-1; reversed s): the mirror's plan, its
    // rows read from the last.
    plan.reversed = true;
    // (A pre-pass in mirrored time whose own mirror is the spec: not owned, see lower.h.)
    plan.mirror = planned == 1
                      ? all.mirror()
                      : std::shared_ptr<const Model>(std::shared_ptr<const Model>(), &all.In(0));
  }
  return plan;
}

}  // namespace

std::string UnsupportedPast(const Model& model, NodeId root) {
  Approaches all(model);
  return all.For(0, root)->why;
}

FormulaPlan LowerFormula(const Model& model, const FormulaDef& def, bool value_kernels) {
  Approaches all(model);
  const std::shared_ptr<const Approach> approach = all.For(0, def.root);
  FormulaPlan plan = LowerBy(all, 0, def, *approach, value_kernels);
  // The horizon is the formula's own, and so is the monitor (which re-evaluates the prefix
  // when the formula is outside its fragment).
  if (plan.reversed || !plan.pre.empty()) {
    plan.horizon = FormulaHorizons(model.formulas)[def.root];
  }
  plan.monitor = PlanMonitor(model, def.root);
  return plan;
}

bool HasOwnValuePlan(const FormulaPlan& plan) {
  return plan.horizon != kInfiniteHorizon && !plan.has_forward() && plan.pre.empty() &&
         !plan.reversed;
}

std::string DescribePasses(const FormulaPlan& plan) {
  std::size_t per_column = 0;
  for (const PrePass& p : plan.pre) per_column += p.per_column ? 1 : 0;
  const std::string each =
      per_column == 0 ? ""
      : per_column == plan.pre.size()
          ? ", once per window end (N times its cost)"
          : fmt::format(", {} of them once per window end (N times their cost)", per_column);
  const std::string pre =
      plan.pre.empty()
          ? ""
          : fmt::format(
                ", after {} pre-pass{} ({} sub-formula whose left operand reads {} its "
                "window's {}, through its time mirror{})",
                plan.pre.size(), plan.pre.size() == 1 ? "" : "es",
                plan.reversed ? "a `U` or `T`" : "an `S`", plan.reversed ? "past" : "before",
                plan.reversed ? "end" : "start", each);
  if (plan.reversed) {
    return ", of the formula's time mirror over the reversed rows (an `S` left operand reads "
           "before its window's start)" +
           pre;
  }
  if (!plan.pre.empty()) return pre;
  if (!plan.has_forward()) return "";
  if (plan.passes.size() == 2) return ", after a forward pass (past-time operators)";
  return fmt::format(
      ", after {} passes over the steps, forward and backward in turn (past-time operators over "
      "future ones)",
      plan.passes.size() - 1);
}

std::string OverTimeCostLine(const FormulaPlan& plan) {
  // (A suffix's past is not its own; a time mirror's or a pre-pass's values are the whole
  // window's: emit_kernels.cc, Signal and Prefix.)
  const bool per_suffix = plan.kernel.has_past || plan.reversed;
  const bool per_prefix = plan.reversed || plan.pre_reads_end;
  const std::string signal =
      !per_suffix
          ? (plan.linear ? "signal in one sweep" : "signal and prefix in one column evaluation")
      : plan.linear ? "signal one evaluation per suffix (N^2)"
      : per_prefix  ? "signal and prefix one column evaluation per suffix or prefix"
                    : "signal one column evaluation per suffix, prefix in one";
  if (plan.monitor.constant) {
    return fmt::format("over time: {}; monitor{} O(1) per row, {} doubles of state", signal,
                       plan.linear ? " and prefix" : "", plan.monitor.members.size());
  }
  return fmt::format(
      "over time: {}{}; monitor keeps every row and re-evaluates the prefix at each push "
      "(outside the constant-memory fragment: {})",
      signal, plan.linear ? ", prefix one evaluation per row (N^2)" : "", plan.monitor.why_not);
}

namespace {

std::string StepCostText(const FormulaPlan& plan, const StepCost& c) {
  const std::size_t flagged = plan.flagged_atoms.size();
  std::string nan_checks;
  if (flagged > 0) {
    nan_checks = fmt::format(", {} NaN check{}", (flagged + 1) / 2, flagged > 2 ? "s" : "");
  }
  std::string minmax = std::to_string(c.minmax);
  if (!plan.clamped_minmax.IsConstant() || plan.clamped_minmax.At(0) != 0) {
    minmax = c.minmax == 0 ? plan.clamped_minmax.Text()
                           : fmt::format("{} + {}", c.minmax, plan.clamped_minmax.Text());
  }
  return fmt::format(
      "{} sqrt, {} min/max, {} add/sub, {} mul/div, {} other math{}; {} doubles of state", c.sqrt,
      minmax, c.addsub, c.muldiv, c.transcendental, nan_checks, c.state_doubles);
}

}  // namespace

std::string CostLine(const FormulaPlan& plan) {
  std::string work;
  if (plan.linear && plan.needs_work()) {
    work = fmt::format(", and {} in work memory", plan.work_doubles.Text());
  }
  return StepCostText(plan, plan.step) + work;
}

std::string ValueCostLine(const FormulaPlan& plan) {
  if (plan.args.used) return StepCostText(plan, plan.args.step);
  if (plan.top.used()) return StepCostText(plan, plan.top.step);
  return "";
}

}  // namespace tltl
