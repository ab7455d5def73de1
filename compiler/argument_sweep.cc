// Plans the square roots after the sweep (argument_sweep.h; docs/codegen.md, "Square roots
// after the sweep"): the top layer, the F/G below it that a distance atom's argument can carry,
// and what the block loops still compute.
#include "argument_sweep.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "lower.h"
#include "top_layer.h"

namespace tltl {
namespace {

// The min/max of a node on robustness values is a max: F and ||.
bool IsMax(FormulaOp op) { return op == FormulaOp::kEventually || op == FormulaOp::kOr; }

bool Unbounded(const FormulaNode& n) {
  return (n.op == FormulaOp::kEventually || n.op == FormulaOp::kAlways) && !n.bounded;
}

// An atom's robustness as a monotone function of a square root of a sum of squares.
struct Chain {
  bool ok = false;
  NodeId root = 0;          // the kSqrt node
  bool decreasing = false;  // the robustness falls as the argument grows
};

class Planner {
 public:
  Planner(const Model& model, const FormulaPlan& plan)
      : model_(model), plan_(plan), g_(model.arith), size_(plan.graph.size()) {}

  ArgumentSweep Run() {
    ArgumentSweep out;
    // One backward sweep with atoms in blocks, in the spec's own time, with no pre-pass.
    if (plan_.block_steps == 0 || plan_.reversed || !plan_.pre.empty() || !plan_.stack_buffers ||
        plan_.has_forward()) {
      return out;
    }
    parents_ = FormulaParents(plan_);
    SumsOfSquares();
    Chains();
    SingleAtoms();
    top_ = TopLayerNodes(plan_, parents_);  // the root, and what only top-layer && and || read
    // Candidates: the top layer's unbounded F/G whose operands qualify; then drop those whose
    // atoms or roots the rest of the sweep also needs, until none does.
    std::vector<NodeId> candidates;
    for (NodeId v : plan_.kernel.nodes) {
      if (top_[v] && !IsLattice(Node(v).op) && Hoistable(v)) candidates.push_back(v);
    }
    while (!candidates.empty()) {
      Mark(candidates);
      const std::size_t before = candidates.size();
      std::vector<NodeId> keep;
      for (NodeId v : candidates) {
        if (AtomsExclusive(v)) keep.push_back(v);
      }
      candidates = keep;
      if (candidates.size() != before) continue;
      Mark(candidates);
      Needed();
      keep.clear();
      for (NodeId v : candidates) {
        if (RootsFree(v)) keep.push_back(v);
      }
      if (keep.size() == candidates.size()) break;
      candidates = keep;
    }
    if (candidates.empty()) return out;
    Mark(candidates);
    Needed();
    Fill(candidates, out);
    return out;
  }

 private:
  const FormulaNode& Node(NodeId id) const { return plan_.graph[id]; }

  // squares_[id]: scalar node `id` is a sum of squares: non-negative, or NaN (so its root is
  // NaN exactly when it is). One pass, children first (no recursion: a sum over a wide vector
  // is a chain of thousands of additions).
  void SumsOfSquares() {
    const auto& nodes = g_.nodes();
    squares_.assign(nodes.size(), false);
    for (std::size_t id = 0; id < nodes.size(); ++id) {
      const ScalarNode& n = nodes[id];
      switch (n.op) {
        case ScalarOp::kSquare:
          squares_[id] = true;
          break;
        case ScalarOp::kMul:
          squares_[id] = n.a == n.b;
          break;
        case ScalarOp::kAdd:
          squares_[id] = squares_[n.a] && squares_[n.b];
          break;
        case ScalarOp::kConst:
          squares_[id] = n.value >= 0;
          break;
        default:
          break;
      }
    }
  }

  // Atom j's margin down to its root: * and / by constants next to the root, then + and - of
  // constants and negations above them (none a mul_add, and no product below a sum, so that
  // no compiler can contract them into an FMA in the loop and not after it, or the other way
  // round), over the root of a sum of squares that the blocks take.
  Chain ChainOf(NodeId j) const {
    Chain c;
    const Atom& atom = model_.atoms[j];
    if (atom.boolean || !(atom.scale > 0) || !std::isfinite(1 / atom.scale)) return c;
    bool seen_sum = false;  // walking down: a +, - or negation above
    NodeId id = atom.margin;
    auto constant = [&](NodeId x) { return g_.IsConst(x) && std::isfinite(g_.ConstValue(x)); };
    for (;;) {
      if (plan_.folded[id] || plan_.mul_add.count(id) > 0 || plan_.loops.by_root.count(id) > 0) {
        return c;
      }
      const ScalarNode& n = g_.node(id);
      switch (n.op) {
        case ScalarOp::kSqrt: {
          const auto& roots = plan_.split.roots;
          if (!squares_[n.a] || std::find(roots.begin(), roots.end(), id) == roots.end()) {
            return c;
          }
          c.ok = true;
          c.root = id;
          return c;
        }
        case ScalarOp::kNeg:
          seen_sum = true;
          c.decreasing = !c.decreasing;
          id = n.a;
          break;
        case ScalarOp::kAdd:
        case ScalarOp::kSub:
          seen_sum = true;
          if (constant(n.b)) {
            id = n.a;
          } else if (constant(n.a)) {
            if (n.op == ScalarOp::kSub) c.decreasing = !c.decreasing;
            id = n.b;
          } else {
            return c;
          }
          break;
        case ScalarOp::kMul:
        case ScalarOp::kDiv: {
          const bool right = constant(n.b);
          if (seen_sum || (!right && !(n.op == ScalarOp::kMul && constant(n.a)))) return c;
          const double k = g_.ConstValue(right ? n.b : n.a);
          if (k == 0) return c;
          if (k < 0) c.decreasing = !c.decreasing;
          id = right ? n.a : n.b;
          break;
        }
        default:
          return c;
      }
    }
  }

  void Chains() {
    chains_.assign(model_.atoms.size(), Chain{});
    for (NodeId j : plan_.kernel.atoms) chains_[j] = ChainOf(j);
  }

  // single_[id]: the atom index node `id` is a function of on arguments (unbounded F/G, &&
  // and || of one atom's values), or -1.
  void SingleAtoms() {
    single_.assign(size_, -1);
    for (NodeId id : plan_.kernel.nodes) {  // children first
      const FormulaNode& n = Node(id);
      if (n.op == FormulaOp::kAtom) {
        single_[id] = chains_[n.a].ok ? static_cast<long>(n.a) : -1;
      } else if (Unbounded(n)) {
        single_[id] = single_[n.a];
      } else if (IsLattice(n.op) && single_[n.a] >= 0 && single_[n.b] == single_[n.a]) {
        single_[id] = single_[n.a];
      }
    }
  }

  // The nodes below v, v excluded.
  std::vector<NodeId> Below(NodeId v) const {
    const FormulaNode& n = Node(v);
    if (IsLeaf(n.op)) return {};
    // (The back end's graph has the model's operands: only past operators are mirrored.)
    std::vector<bool> reach = model_.Reachable(n.a);
    if (IsBinary(n.op)) {
      const std::vector<bool> right = model_.Reachable(n.b);
      for (std::size_t id = 0; id < reach.size(); ++id) reach[id] = reach[id] || right[id];
    }
    std::vector<NodeId> out;
    for (std::size_t id = 0; id < reach.size(); ++id) {
      if (reach[id]) out.push_back(static_cast<NodeId>(id));  // children first
    }
    return out;
  }

  // The operand tree of F (||) or G (&&) v, flattened through its own lattice operator: its
  // leaves, or nothing when a node of it is shared with the rest of the formula.
  std::vector<NodeId> Leaves(NodeId v) const {
    const FormulaOp lattice = IsMax(Node(v).op) ? FormulaOp::kOr : FormulaOp::kAnd;
    const std::vector<NodeId> below = Below(v);
    std::vector<bool> in(size_, false);
    in[v] = true;
    for (NodeId u : below) in[u] = true;
    for (NodeId u : below) {
      if (Node(u).op == FormulaOp::kAtom) continue;  // AtomsExclusive
      for (NodeId p : parents_[u]) {
        if (!in[p]) return {};
      }
    }
    std::vector<NodeId> leaves, stack{Node(v).a};
    std::vector<bool> seen(size_, false);
    while (!stack.empty()) {
      const NodeId u = stack.back();
      stack.pop_back();
      if (seen[u]) continue;
      seen[u] = true;
      if (Node(u).op == lattice) {
        stack.push_back(Node(u).a);
        stack.push_back(Node(u).b);
      } else {
        leaves.push_back(u);
      }
    }
    std::sort(leaves.begin(), leaves.end());
    return leaves;
  }

  bool Hoistable(NodeId v) const {
    if (!Unbounded(Node(v))) return false;
    const std::vector<NodeId> leaves = Leaves(v);
    if (leaves.empty()) return false;
    for (NodeId l : leaves) {
      if (single_[l] < 0) return false;
    }
    return true;
  }

  // in_[u]: u is a hoisted node or below one; the atoms among them.
  void Mark(const std::vector<NodeId>& hoisted) {
    in_.assign(size_, false);
    arg_only_.assign(model_.atoms.size(), false);
    for (NodeId v : hoisted) {
      in_[v] = true;
      for (NodeId u : Below(v)) {
        in_[u] = true;
        if (Node(u).op == FormulaOp::kAtom) arg_only_[Node(u).a] = true;
      }
    }
  }

  // Every parent of v's atoms is itself hoisted or below a hoisted node: the sweep needs
  // none of them as a robustness value.
  bool AtomsExclusive(NodeId v) const {
    for (NodeId u : Below(v)) {
      if (Node(u).op != FormulaOp::kAtom) continue;
      for (NodeId p : parents_[u]) {
        if (!in_[p]) return false;
      }
    }
    return true;
  }

  // The scalar statements the block loops need: the margins of the atoms still computed, and
  // the arguments of the others' roots.
  void Needed() {
    needed_.assign(g_.nodes().size(), false);
    for (NodeId j : plan_.kernel.atoms) {
      if (!arg_only_[j]) needed_[model_.atoms[j].margin] = true;
    }
    roots_needed_ = needed_;  // the scalars the robustness atoms need (RootsFree)
    const auto& scalars = plan_.kernel.scalars;
    auto close = [&](std::vector<bool>& set) {
      for (auto it = scalars.rbegin(); it != scalars.rend(); ++it) {  // parents first
        if (!set[*it] || plan_.folded[*it]) continue;
        for (NodeId c : StatementOperands(model_, plan_, *it)) set[c] = true;
      }
    };
    close(roots_needed_);
    for (NodeId j : plan_.kernel.atoms) {
      if (arg_only_[j]) needed_[g_.node(chains_[j].root).a] = true;
    }
    for (std::size_t k = 0; k < needed_.size(); ++k) needed_[k] = needed_[k] || roots_needed_[k];
    close(needed_);
  }

  // No atom of v has a root the robustness atoms also need (sqrt_lanes takes roots in place).
  bool RootsFree(NodeId v) const {
    for (NodeId u : Below(v)) {
      if (Node(u).op == FormulaOp::kAtom && roots_needed_[chains_[Node(u).a].root]) return false;
    }
    return true;
  }

  void Fill(const std::vector<NodeId>& hoisted, ArgumentSweep& out) const {
    out.used = true;
    out.skipped.assign(size_, false);
    out.arg_max.assign(size_, false);
    out.arg_only = arg_only_;
    out.root_of.assign(model_.atoms.size(), 0);
    for (NodeId j : plan_.kernel.atoms) {
      if (arg_only_[j]) out.root_of[j] = chains_[j].root;
    }
    std::vector<bool> hoisted_set(size_, false), arg(size_, false);
    for (NodeId v : hoisted) {
      hoisted_set[v] = true;
      for (NodeId l : Leaves(v)) {
        arg[l] = true;
        for (NodeId u : Below(l)) arg[u] = true;
      }
    }
    for (NodeId id : plan_.kernel.nodes) {  // children first
      const FormulaNode& n = Node(id);
      if (in_[id]) {
        out.skipped[id] = true;  // the lattice nodes flattened into a hoisted node: nothing
        if (hoisted_set[id]) out.hoisted.push_back(id);
        if (!arg[id]) continue;
        out.arg_nodes.push_back(id);
        out.arg_max[id] = IsMax(n.op) != chains_[static_cast<NodeId>(single_[id])].decreasing;
      } else if (top_[id] && IsLattice(n.op)) {
        out.skipped[id] = true;
        out.after.push_back(id);
      }
    }
    // The top layer's operands that the sweep computes (in the top layer or not: a node of the
    // rest of the formula may also be one) and no sweep state holds.
    out.kept = KeptOperands(plan_, out.after, out.skipped);
    for (NodeId v : hoisted) {
      const bool max = IsMax(Node(v).op);
      const std::size_t first = out.channels.size();
      for (NodeId l : Leaves(v)) {
        const auto atom = static_cast<NodeId>(single_[l]);
        std::size_t c = first;
        while (c < out.channels.size() && out.channels[c].atom != atom) ++c;
        if (c == out.channels.size()) {
          out.channels.push_back({v, atom, max != chains_[atom].decreasing, {}});
        }
        out.channels[c].leaves.push_back(l);
      }
    }
    for (NodeId j : plan_.kernel.atoms) {
      if (!arg_only_[j]) out.atoms.push_back(j);
    }
    out.needed = needed_;
    for (NodeId r : plan_.split.roots) {
      if (roots_needed_[r]) out.roots.push_back(r);
    }
    // The second block loop reads the state row for a statement after a root that reads it,
    // or for an atom whose margin is a state component.
    const auto& snodes = g_.nodes();
    for (NodeId id : plan_.kernel.scalars) {
      if (!plan_.split.after[id] || !roots_needed_[id] || plan_.folded[id]) continue;
      if (auto r = plan_.loops.by_root.find(id); r != plan_.loops.by_root.end()) {
        if (r->second.reads_state) out.reads_state_after = true;
      }
      if (snodes[id].op == ScalarOp::kSqrt) continue;  // read from its block buffer
      for (NodeId c : StatementOperands(model_, plan_, id)) {
        if (snodes[c].op == ScalarOp::kState) out.reads_state_after = true;
      }
    }
    for (NodeId j : out.atoms) {
      if (snodes[model_.atoms[j].margin].op == ScalarOp::kState) out.reads_state_after = true;
    }
    Cost(out);
    // The first one for a root's argument that is a state component, or for a statement
    // before the roots that reads one.
    for (NodeId r : plan_.split.roots) {
      if (snodes[snodes[r].a].op == ScalarOp::kState) out.reads_state_before = true;
    }
    for (NodeId id : plan_.kernel.scalars) {
      if (plan_.split.after[id] || !needed_[id] || plan_.folded[id]) continue;
      if (snodes[id].op == ScalarOp::kState) continue;
      if (auto r = plan_.loops.by_root.find(id); r != plan_.loops.by_root.end()) {
        if (r->second.reads_state) out.reads_state_before = true;
      }
      for (NodeId c : StatementOperands(model_, plan_, id)) {
        if (snodes[c].op == ScalarOp::kState) out.reads_state_before = true;
      }
    }
  }

  // The value kernel's step: the arithmetic it still computes (counted as PlanKernel counts
  // the atoms'), the recurrences of the nodes it steps, one min/max per node on arguments and
  // per channel leaf; its state: theirs, the NaN flag, the running values on arguments, the
  // channels and the kept values.
  void Cost(ArgumentSweep& out) const {
    StepCost& c = out.step;
    for (NodeId id : plan_.kernel.scalars) {
      if (needed_[id]) CountScalarOp(g_.node(id).op, c);
    }
    for (NodeId j : out.atoms) c.muldiv += model_.atoms[j].scale != 1;
    for (NodeId id : plan_.kernel.nodes) {
      if (out.skipped[id]) continue;
      const StepCost& n = plan_.nodes[id].cost;
      c.sqrt += n.sqrt;
      c.minmax += n.minmax;
      c.addsub += n.addsub;
      c.muldiv += n.muldiv;
      c.transcendental += n.transcendental;
      c.state_doubles += n.state_doubles;
    }
    if (!plan_.flagged_atoms.empty()) ++c.state_doubles;  // nan_seen
    for (NodeId id : out.arg_nodes) {
      if (Node(id).op == FormulaOp::kAtom) continue;
      ++c.minmax;
      if (Unbounded(Node(id))) ++c.state_doubles;
    }
    for (const ArgumentSweep::Channel& ch : out.channels) {
      c.minmax += static_cast<int>(ch.leaves.size());
      ++c.state_doubles;
    }
    c.state_doubles += static_cast<int>(out.kept.size());
    out.roots_after = static_cast<int>(out.channels.size());
  }

  const Model& model_;
  const FormulaPlan& plan_;
  const ScalarGraph& g_;
  const std::size_t size_;
  std::vector<std::vector<NodeId>> parents_;
  std::vector<Chain> chains_;
  std::vector<bool> top_, in_, arg_only_, needed_, roots_needed_, squares_;
  std::vector<long> single_;
};

}  // namespace

ArgumentSweep PlanArgumentSweep(const Model& model, const FormulaPlan& plan) {
  return Planner(model, plan).Run();
}

}  // namespace tltl
