// Plans the single value kernel's top layer after the loop (top_layer.h; docs/codegen.md,
// "The top layer after the loop").
#include "top_layer.h"

#include "lower.h"

namespace tltl {

std::vector<std::vector<NodeId>> FormulaParents(const FormulaPlan& plan) {
  std::vector<std::vector<NodeId>> parents(plan.graph.size());
  for (NodeId id : plan.kernel.nodes) {
    const FormulaNode& n = plan.graph[id];
    if (IsLeaf(n.op)) continue;
    parents[n.a].push_back(id);
    if (IsBinary(n.op) && n.b != n.a) parents[n.b].push_back(id);
  }
  return parents;
}

std::vector<bool> TopLayerNodes(const FormulaPlan& plan,
                                const std::vector<std::vector<NodeId>>& parents) {
  std::vector<bool> top(plan.graph.size(), false);
  top[plan.kernel.root] = true;
  const auto& nodes = plan.kernel.nodes;
  for (auto it = nodes.rbegin(); it != nodes.rend(); ++it) {  // parents first
    if (*it == plan.kernel.root || parents[*it].empty()) continue;
    bool all = true;
    for (NodeId p : parents[*it]) all = all && top[p] && IsLattice(plan.graph[p].op);
    top[*it] = all;
  }
  return top;
}

bool ValueIsState(const FormulaPlan& plan, NodeId id) {
  const FormulaNode& n = plan.graph[id];
  switch (n.op) {
    case FormulaOp::kTrue:
    case FormulaOp::kFalse:
      return true;
    case FormulaOp::kEventually:
    case FormulaOp::kAlways:
      return !n.bounded;
    case FormulaOp::kUntil:
      return !n.bounded && plan.rho_inf;
    case FormulaOp::kThen:
      return plan.rho_inf && plan.node(id).covered;
    default:
      return false;
  }
}

std::vector<NodeId> KeptOperands(const FormulaPlan& plan, const std::vector<NodeId>& after,
                                 const std::vector<bool>& skipped) {
  std::vector<bool> kept(plan.graph.size(), false);
  for (NodeId id : after) {
    for (NodeId c : {plan.graph[id].a, plan.graph[id].b}) {
      kept[c] = !skipped[c] && !ValueIsState(plan, c);
    }
  }
  std::vector<NodeId> out;
  for (NodeId id : plan.kernel.nodes) {  // children first
    if (kept[id]) out.push_back(id);
  }
  return out;
}

TopLayer PlanTopLayer(const FormulaPlan& plan) {
  TopLayer out;
  if (!plan.linear || plan.has_forward() || plan.args.used) return out;
  const std::vector<bool> top = TopLayerNodes(plan, FormulaParents(plan));
  out.skipped.assign(plan.graph.size(), false);
  for (NodeId id : plan.kernel.nodes) {  // children first
    if (!top[id] || !IsLattice(plan.graph[id].op)) continue;
    out.skipped[id] = true;
    out.after.push_back(id);
  }
  out.kept = KeptOperands(plan, out.after, out.skipped);
  out.step = plan.step;
  for (NodeId id : plan.kernel.nodes) {
    if (out.skipped[id]) out.step.minmax -= plan.node(id).cost.minmax;
  }
  out.step.state_doubles += static_cast<int>(out.kept.size());
  return out;
}

}  // namespace tltl
