// The interpreter's cost model: window shapes propagated from the roots, closed-form sums of
// the per-window costs over those shapes.
#include "interpreter_cost.h"

#include <algorithm>

namespace tltl {

namespace {

// The windows a node is evaluated on, ordered by how many there are.
// Prefixes are as many and as long as the suffixes, but below a temporal operator they ask
// for every window [t, e].
enum Shape : int { kNone = 0, kRoot = 1, kSuffixes = 2, kPrefixes = 3, kAllWindows = 4 };

// Sums over the windows of a shape of a per-window cost that is a constant, L, or
// L(L+1)/2 for a window of L steps (n steps in all).
double SumConstant(Shape s, double n) {
  return s == kRoot ? 1 : s != kAllWindows ? n : n * (n + 1) / 2;
}
double SumLinear(Shape s, double n) {
  return s == kRoot ? n : s != kAllWindows ? n * (n + 1) / 2 : n * (n + 1) * (n + 2) / 6;
}
double SumQuadratic(Shape s, double n) {
  return s == kRoot         ? n * (n + 1) / 2
         : s != kAllWindows ? n * (n + 1) * (n + 2) / 6
                            : n * (n + 1) * (n + 2) * (n + 3) / 24;
}

// The operations of node `node` over the windows of shape `s`.
double NodeOperations(const FormulaNode& node, Shape s, double n) {
  // A bounded operator reads at most hi - lo + 1 steps of each window.
  double width = node.bounded ? std::min(n, static_cast<double>(node.hi - node.lo + 1)) : n;
  switch (node.op) {
    case FormulaOp::kEventually:
    case FormulaOp::kAlways:
    case FormulaOp::kOnce:
    case FormulaOp::kHistorically:
      return node.bounded ? std::min(SumLinear(s, n), width * SumConstant(s, n)) : SumLinear(s, n);
    case FormulaOp::kSince:  // the mirror of U
    case FormulaOp::kUntil:
    case FormulaOp::kThen: {
      if (!node.bounded || node.op == FormulaOp::kThen) return SumQuadratic(s, n);
      // t' in [a + lo, a + hi], each reading the left operand on t' - a windows.
      double reach = std::min(n, static_cast<double>(node.hi) + 1);
      return std::min(SumQuadratic(s, n), width * reach * SumConstant(s, n));
    }
    default:
      return 2 * SumConstant(s, n);
  }
}

}  // namespace

InterpreterCost EstimateInterpreterCost(const Model& model, const std::vector<NodeId>& roots,
                                        std::size_t steps, RootWindows windows) {
  const auto& nodes = model.formulas.nodes();
  const double n = static_cast<double>(steps);
  std::vector<Shape> shape(nodes.size(), kNone);
  const Shape root_shape = windows == RootWindows::kWhole      ? kRoot
                           : windows == RootWindows::kSuffixes ? kSuffixes
                                                               : kPrefixes;
  for (NodeId root : roots) shape[root] = std::max(shape[root], root_shape);
  // Children have smaller ids than their parents: one backward pass sees every parent first.
  auto widen = [&](NodeId child, Shape s) { shape[child] = std::max(shape[child], s); };
  for (std::size_t id = nodes.size(); id-- > 0;) {
    const FormulaNode& node = nodes[id];
    Shape s = shape[id];
    if (s == kNone || IsLeaf(node.op)) continue;
    Shape below = s >= kPrefixes ? kAllWindows : kSuffixes;
    switch (node.op) {
      case FormulaOp::kNext:
      case FormulaOp::kEventually:
      case FormulaOp::kAlways:
      case FormulaOp::kPrevious:
      case FormulaOp::kOnce:
      case FormulaOp::kHistorically:
        widen(node.a, below);
        break;
      case FormulaOp::kUntil:
      case FormulaOp::kThen:
      case FormulaOp::kSince:
        widen(node.a, kAllWindows);  // read on every window [t'', t']
        widen(node.b, below);
        break;
      default:
        widen(node.a, s);
        if (IsBinary(node.op)) widen(node.b, s);
        break;
    }
  }
  InterpreterCost cost;
  cost.operations = n * static_cast<double>(model.atoms.size());  // the atoms, once per step
  constexpr double kBytesPerMemoEntry = 48;                       // an unordered_map node
  for (std::size_t id = 0; id < nodes.size(); ++id) {
    if (shape[id] == kNone) continue;
    // A node with past and future operators below it depends on its position, its window's
    // start and its window's end: on every window, each of its n positions.
    const double positions = nodes[id].past && nodes[id].future && shape[id] == kAllWindows ? n : 1;
    cost.operations += positions * NodeOperations(nodes[id], shape[id], n);
    if (!IsLeaf(nodes[id].op)) {
      cost.memo_bytes += positions * kBytesPerMemoEntry * SumConstant(shape[id], n);
    }
  }
  return cost;
}

}  // namespace tltl
