// The horizon analysis (horizon.h), from the normative semantics in docs/language.md.
#include "horizon.h"

#include <algorithm>

#include <fmt/format.h>

namespace tltl {

std::int64_t HorizonSum(std::int64_t a, std::int64_t b) {
  if (a == kInfiniteHorizon || b == kInfiniteHorizon) return kInfiniteHorizon;
  return a + b > kMaxFiniteHorizon ? kInfiniteHorizon : a + b;
}

std::int64_t NodeHorizon(const FormulaNode& n, const std::vector<std::int64_t>& h) {
  switch (n.op) {
    case FormulaOp::kTrue:
    case FormulaOp::kFalse:
    case FormulaOp::kAtom:  // read at s_a
      return 0;
    case FormulaOp::kNot:
      return h[n.a];
    case FormulaOp::kAnd:
    case FormulaOp::kOr:
    case FormulaOp::kImplies:
      return std::max(h[n.a], h[n.b]);
    case FormulaOp::kNext:  // rho(p, a+1, e) if a < e: the same for every e >= a + 1 + H(p)
      return HorizonSum(h[n.a], 1);
    case FormulaOp::kEventually:
    case FormulaOp::kAlways:  // t in [a+l, min(a+h, e)], each read on [t, e]
      return n.bounded ? HorizonSum(h[n.a], n.hi) : kInfiniteHorizon;
    case FormulaOp::kUntil:
      // t' in [a+l, min(a+h, e)]: q read on [t', e]; p on [t'', t'], which ends at t'
      // whatever e is, so it reads no row past a + h.
      return n.bounded ? HorizonSum(h[n.b], n.hi) : kInfiniteHorizon;
    // Past operators read their operands at or before their position: Y p at t - 1,
    // O[l,h] p and H[l,h] p at t' <= t - l, each with the operand's own horizon.
    case FormulaOp::kPrevious:
      return h[n.a] == kInfiniteHorizon ? h[n.a] : std::max<std::int64_t>(h[n.a] - 1, 0);
    case FormulaOp::kOnce:
    case FormulaOp::kHistorically:
      if (h[n.a] == kInfiniteHorizon || !n.bounded) return h[n.a];
      return std::max<std::int64_t>(h[n.a] - n.lo, 0);
    case FormulaOp::kSince:
      // q at t' <= t; p at t'' in (t', t] on windows [t', e]: neither reads past t + H.
      return std::max(h[n.a], h[n.b]);
    default:  // T (unbounded), and any operator this analysis does not know: every row
      return kInfiniteHorizon;
  }
}

std::vector<std::int64_t> FormulaHorizons(const FormulaGraph& graph) {
  const auto& nodes = graph.nodes();
  std::vector<std::int64_t> h(nodes.size(), 0);
  for (std::size_t id = 0; id < nodes.size(); ++id) h[id] = NodeHorizon(nodes[id], h);
  return h;
}

std::string DescribeHorizon(std::int64_t horizon) {
  if (horizon == kInfiniteHorizon) return "infinite: reads every row";
  return fmt::format("{} step{}: reads rows 0..min(n-1, {})", horizon, horizon == 1 ? "" : "s",
                     horizon);
}

}  // namespace tltl
