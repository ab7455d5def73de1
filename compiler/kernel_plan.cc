// Kernel planning: reachability, window independence, the kernel class and step costs.
#include "kernel_plan.h"

#include <algorithm>

namespace tltl {

namespace {

bool IsBoolean(FormulaOp op) {
  return op == FormulaOp::kNot || op == FormulaOp::kAnd || op == FormulaOp::kOr ||
         op == FormulaOp::kImplies;
}

}  // namespace

std::string DescribeClass(KernelClass kind) {
  switch (kind) {
    case KernelClass::kLinear:
      return "linear: one backward sweep, O(N) time, state independent of N";
    case KernelClass::kQuadratic:
      return "quadratic: a U/T left operand is temporal (truncated windows); O(N^2) time, "
             "O(N) work memory";
    case KernelClass::kCubic:
      return "cubic: a U/T has temporal operands on both sides (or bounds and a temporal left "
             "operand); O(N^3) time, O(N^2) work memory";
  }
  return "";
}

void CountScalarOp(ScalarOp op, StepCost& cost) {
  switch (op) {
    case ScalarOp::kSqrt:
      ++cost.sqrt;
      break;
    case ScalarOp::kMin:
    case ScalarOp::kMax:
      ++cost.minmax;
      break;
    case ScalarOp::kAdd:
    case ScalarOp::kSub:
    case ScalarOp::kNeg:
      ++cost.addsub;
      break;
    case ScalarOp::kMul:
    case ScalarOp::kDiv:
    case ScalarOp::kSquare:
      ++cost.muldiv;
      break;
    case ScalarOp::kConst:
    case ScalarOp::kState:
      break;
    default:
      ++cost.transcendental;
      break;
  }
}

KernelPlan PlanKernel(const Model& model, NodeId root, const std::vector<bool>& pre_evaluated,
                      const std::vector<bool>& per_column) {
  KernelPlan plan;
  plan.root = root;
  const auto& fnodes = model.formulas.nodes();
  std::vector<bool> reach = model.Reachable(root);
  plan.pre_evaluated = pre_evaluated;
  plan.pre_evaluated.resize(fnodes.size(), false);
  plan.pre_per_column = per_column;
  plan.pre_per_column.resize(fnodes.size(), false);
  const auto& pre = plan.pre_evaluated;
  // The nodes the kernel computes itself: reached without passing through a pre-evaluated one.
  const std::vector<bool> own = model.Reachable(root, pre);
  plan.window_independent.assign(fnodes.size(), false);
  plan.left_safe.assign(fnodes.size(), false);
  plan.past_safe.assign(fnodes.size(), false);
  plan.stepped.assign(fnodes.size(), false);
  auto& wi = plan.window_independent;
  for (NodeId id = 0; id < fnodes.size(); ++id) {
    const FormulaNode& n = fnodes[id];
    const bool operands_wi = IsLeaf(n.op) || (wi[n.a] && (!IsBinary(n.op) || wi[n.b]));
    // The past-safe S left operands: read at t'' in (t', t] on windows that start at t', so
    // Y p and O/H[l,h] p with h <= 1 over a formula without past operators read nothing before
    // t'' - 1 >= t' (the mirror of the U left operands below), nor do Boolean and future
    // operators over such operands.
    const bool state = !n.temporal;
    const bool back_shifted = (n.op == FormulaOp::kPrevious ||
                               ((n.op == FormulaOp::kOnce || n.op == FormulaOp::kHistorically) &&
                                n.bounded && n.hi <= 1)) &&
                              !fnodes[n.a].past;
    plan.past_safe[id] = state || back_shifted ||
                         ((IsBoolean(n.op) || IsFuture(n.op)) && plan.past_safe[n.a] &&
                          (!IsBinary(n.op) || plan.past_safe[n.b]));
    wi[id] = (pre[id] && !plan.pre_per_column[id]) || IsLeaf(n.op) ||
             (IsBoolean(n.op) && operands_wi) ||
             (IsPast(n.op) && operands_wi && (!IsBinary(n.op) || plan.past_safe[n.a]));
    plan.stepped[id] = wi[id] && n.past;
    // A left operand read on windows [t'', t'] with t'' < t': X p and F/G[l,h] p with h <= 1
    // read nothing past t''+1 <= t', so they behave like state predicates there.
    bool shifted = (n.op == FormulaOp::kNext ||
                    ((n.op == FormulaOp::kEventually || n.op == FormulaOp::kAlways) && n.bounded &&
                     n.hi <= 1)) &&
                   wi[n.a];
    plan.left_safe[id] =
        wi[id] || shifted ||
        (IsBoolean(n.op) && plan.left_safe[n.a] && (!IsBinary(n.op) || plan.left_safe[n.b]));
    // (Below a pre-evaluated node only the atoms: every atom of the formula keeps its slot
    // in the derivative codes, and the pre-passes' atoms are the main evaluation's.)
    if (!reach[id] || (!own[id] && n.op != FormulaOp::kAtom)) continue;
    plan.nodes.push_back(id);
  }
  plan.atoms = model.AtomsOf(root);

  // Kernel class.
  bool quadratic = false, cubic = false;
  for (NodeId id : plan.nodes) {
    const FormulaNode& n = fnodes[id];
    if (n.op != FormulaOp::kUntil && n.op != FormulaOp::kThen) continue;
    if (plan.left_safe[n.a]) continue;
    quadratic = true;
    if (!plan.window_independent[n.b] || n.bounded) cubic = true;
  }
  plan.kind = cubic       ? KernelClass::kCubic
              : quadratic ? KernelClass::kQuadratic
                          : KernelClass::kLinear;
  // Every window the kernels evaluate starts at step 0 (docs/codegen.md, "Past-time
  // operators"), except the windows of an S's left operand: one that reads before its
  // window's start needs values that depend on the start, which no kernel keeps.
  for (NodeId id : plan.nodes) {
    const FormulaNode& n = fnodes[id];
    if (!IsPast(n.op)) continue;
    plan.has_past = true;
    if (!plan.past_unsupported.empty() || pre[id]) continue;
    if (IsBinary(n.op) && !plan.past_safe[n.a]) {  // S (or T's mirror)
      plan.past_unsupported =
          "the left operand of `S` reads before the window's start (a past operator other "
          "than `Y p`, `O[l,1] p` or `H[l,1] p` over a formula without past operators in it)";
    }
  }
  // Scalar nodes the atoms need.
  const auto& snodes = model.arith.nodes();
  std::vector<bool> need(snodes.size(), false);
  for (NodeId a : plan.atoms) need[model.atoms[a].margin] = true;
  for (std::size_t id = snodes.size(); id-- > 0;) {
    if (!need[id]) continue;
    int arity = Arity(snodes[id].op);
    if (arity > 0) need[snodes[id].a] = true;
    if (arity > 1) need[snodes[id].b] = true;
  }
  for (NodeId id = 0; id < snodes.size(); ++id) {
    if (!need[id] || snodes[id].op == ScalarOp::kConst) continue;
    plan.scalars.push_back(id);
    if (snodes[id].op == ScalarOp::kState) plan.reads_state = true;
  }

  // Step costs of the atoms' arithmetic (the emitter adds its formula recurrences).
  StepCost& c = plan.cost;
  for (NodeId id : plan.scalars) CountScalarOp(snodes[id].op, c);
  for (NodeId a : plan.atoms) c.muldiv += model.atoms[a].scale != 1;
  return plan;
}

}  // namespace tltl
