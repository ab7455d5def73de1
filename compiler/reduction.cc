// Wide vector reductions as loops (reduction.h): finding the chains of `+` in the scalar DAG,
// cutting them into runs of terms of one shape, and printing a run's loop.
#include "reduction.h"

#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "codegen.h"
#include "names.h"

namespace tltl {

namespace {

// The largest term template a loop takes (nodes of its body); bigger terms stay straight-line.
constexpr std::size_t kMaxBodyNodes = 64;

// Builds a run's template from two consecutive terms and checks further terms against it.
class TemplateBuilder {
 public:
  explicit TemplateBuilder(const ScalarGraph& graph) : g_(graph) {}

  // The template of terms x0 (k = 0) and x1 (k = 1); false when their shapes differ.
  bool Build(NodeId x0, NodeId x1, LoopRun& run) {
    run_ = &run;
    std::map<NodeId, NodeId> seen;
    const auto root = BuildNode(x0, x1, seen);
    if (!root || run.body.nodes().size() > kMaxBodyNodes) return false;
    run.root = *root;
    return true;
  }

  // Whether term `x` (term k of the run) has the template's shape; appends its constants.
  bool Match(NodeId x0, NodeId x, std::int64_t k) {
    std::map<NodeId, NodeId> seen;
    std::vector<std::pair<std::size_t, double>> values;
    if (!MatchNode(x0, x, k, seen, values)) return false;
    for (const auto& [leaf, v] : values) run_->leaves[leaf].values.push_back(v);
    return true;
  }

 private:
  struct Info {
    NodeId body = 0;
    int leaf = -1;  // the leaf's index, or -1 for an operation
  };

  std::optional<NodeId> BuildNode(NodeId x0, NodeId x1, std::map<NodeId, NodeId>& seen) {
    if (auto it = info_.find(x0); it != info_.end()) {
      if (seen.at(x0) != x1) return std::nullopt;  // shared in term 0, not in term 1
      return it->second.body;
    }
    const ScalarNode& a = g_.node(x0);
    const ScalarNode& b = g_.node(x1);
    LoopLeaf leaf;
    if (a.op == ScalarOp::kConst && b.op == ScalarOp::kConst) {
      leaf.kind = LoopLeaf::kColumn;
      leaf.values = {a.value, b.value};
    } else if (a.op == ScalarOp::kState && b.op == ScalarOp::kState) {
      leaf.kind = LoopLeaf::kIndexed;
      leaf.base = a.index;
      leaf.stride = static_cast<std::int64_t>(b.index) - static_cast<std::int64_t>(a.index);
    } else if (x0 == x1) {
      leaf.kind = LoopLeaf::kFixed;
      leaf.fixed = x0;
    } else if (a.op == b.op) {
      const int arity = Arity(a.op);
      auto ca = BuildNode(a.a, b.a, seen);
      if (!ca) return std::nullopt;
      NodeId cb = 0;
      if (arity == 2) {
        auto c = BuildNode(a.b, b.b, seen);
        if (!c) return std::nullopt;
        cb = *c;
      }
      // (The body has no constants, columns are leaves: Apply folds nothing.)
      const NodeId id = run_->body.Apply(a.op, *ca, cb);
      info_[x0] = {id, -1};
      seen[x0] = x1;
      return id;
    } else {
      return std::nullopt;
    }
    const auto index = static_cast<std::uint32_t>(run_->leaves.size());
    run_->leaves.push_back(leaf);
    const NodeId id = run_->body.State(index);
    info_[x0] = {id, static_cast<int>(index)};
    seen[x0] = x1;
    return id;
  }

  bool MatchNode(NodeId x0, NodeId x, std::int64_t k, std::map<NodeId, NodeId>& seen,
                 std::vector<std::pair<std::size_t, double>>& values) {
    if (auto it = seen.find(x0); it != seen.end()) return it->second == x;
    seen[x0] = x;
    const Info& info = info_.at(x0);
    const ScalarNode& n = g_.node(x);
    if (info.leaf >= 0) {
      const LoopLeaf& leaf = run_->leaves[static_cast<std::size_t>(info.leaf)];
      switch (leaf.kind) {
        case LoopLeaf::kColumn:
          if (n.op != ScalarOp::kConst) return false;
          values.emplace_back(static_cast<std::size_t>(info.leaf), n.value);
          return true;
        case LoopLeaf::kIndexed:
          return n.op == ScalarOp::kState &&
                 static_cast<std::int64_t>(n.index) == leaf.base + k * leaf.stride;
        case LoopLeaf::kFixed:
          return x == leaf.fixed;
      }
      return false;
    }
    const ScalarNode& t = g_.node(x0);
    if (n.op != t.op) return false;
    if (!MatchNode(t.a, n.a, k, seen, values)) return false;
    return Arity(t.op) < 2 || MatchNode(t.b, n.b, k, seen, values);
  }

  const ScalarGraph& g_;
  LoopRun* run_ = nullptr;
  std::map<NodeId, Info> info_;
};

// The runs of terms [1, m) of one shape, each of kMaxStraightTerms terms or more (a vector of
// 17 components: t_0 and a loop of 16).
std::vector<LoopRun> FindRuns(const ScalarGraph& graph, const std::vector<NodeId>& terms) {
  std::vector<LoopRun> runs;
  std::size_t j = 1;
  while (j + kMaxStraightTerms <= terms.size()) {
    LoopRun run;
    TemplateBuilder builder(graph);
    std::size_t end = j + 1;
    if (builder.Build(terms[j], terms[j + 1], run)) {
      end = j + 2;
      while (end < terms.size() &&
             builder.Match(terms[j], terms[end], static_cast<std::int64_t>(end - j))) {
        ++end;
      }
    }
    if (end - j >= kMaxStraightTerms) {
      run.first = j;
      run.count = end - j;
      runs.push_back(std::move(run));
      j = end;
    } else {
      ++j;
    }
  }
  return runs;
}

// `s[b + k]`, `s[b + 3 * k]`, `s[b]`.
std::string IndexedText(const char* array, const LoopLeaf& leaf) {
  if (leaf.stride == 0) return fmt::format("{}[{}]", array, leaf.base);
  const std::string k = leaf.stride == 1 ? "k" : fmt::format("{} * k", leaf.stride);
  if (leaf.stride < 0) {
    return fmt::format("{}[{} - {} * k]", array, leaf.base, -leaf.stride);
  }
  return leaf.base == 0 ? fmt::format("{}[{}]", array, k)
                        : fmt::format("{}[{} + {}]", array, leaf.base, k);
}

bool AllEqual(const std::vector<double>& v) {
  for (double x : v) {
    if (!(x == v[0] && std::signbit(x) == std::signbit(v[0]))) return false;
  }
  return true;
}

}  // namespace

VectorLoops PlanVectorLoops(const ScalarGraph& graph, const std::vector<NodeId>& scalars,
                            const std::vector<NodeId>& margins) {
  VectorLoops loops;
  // Uses of every node by the kernel's scalars and atoms.
  std::map<NodeId, int> uses;
  std::map<NodeId, NodeId> user;
  for (NodeId id : scalars) {
    const ScalarNode& n = graph.node(id);
    const int arity = Arity(n.op);
    if (arity > 0) ++uses[n.a], user[n.a] = id;
    if (arity > 1) ++uses[n.b], user[n.b] = id;
  }
  for (NodeId m : margins) uses[m] += 2;  // a margin is a chain's top
  // A link: a `+` whose only use is as the left operand of another `+`.
  auto link = [&](NodeId id) {
    if (graph.node(id).op != ScalarOp::kAdd || uses[id] != 1) return false;
    const ScalarNode& p = graph.node(user[id]);
    return p.op == ScalarOp::kAdd && p.a == id && p.b != id;
  };
  for (auto it = scalars.rbegin(); it != scalars.rend(); ++it) {  // parents first
    const NodeId id = *it;
    if (graph.node(id).op != ScalarOp::kAdd || link(id)) continue;
    std::vector<NodeId> rights;
    NodeId at = id;
    while (true) {
      rights.push_back(graph.node(at).b);
      const NodeId left = graph.node(at).a;
      if (!link(left)) {
        rights.push_back(left);
        break;
      }
      at = left;
    }
    if (rights.size() <= kMaxStraightTerms) continue;
    Reduction r;
    r.root = id;
    r.terms.assign(rights.rbegin(), rights.rend());
    r.runs = FindRuns(graph, r.terms);
    if (r.runs.empty()) continue;
    std::set<NodeId> deps;
    std::size_t run = 0;
    for (std::size_t j = 0; j < r.terms.size(); ++j) {
      if (run < r.runs.size() && r.runs[run].first == j) {
        LoopRun& loop = r.runs[run];
        loop.table_prefix = fmt::format("vec{}_{}_", id, run);
        for (const LoopLeaf& leaf : loop.leaves) {
          if (leaf.kind == LoopLeaf::kFixed) deps.insert(leaf.fixed);
          if (leaf.kind == LoopLeaf::kIndexed) r.reads_state = true;
        }
        j += loop.count - 1;
        ++run;
        continue;
      }
      deps.insert(r.terms[j]);
    }
    r.deps.assign(deps.begin(), deps.end());
    loops.by_root.emplace(id, std::move(r));
  }
  // The straight-line scalars: what the margins reach, through the reductions' dependencies.
  std::set<NodeId> keep;
  std::vector<NodeId> stack(margins.begin(), margins.end());
  while (!stack.empty()) {
    const NodeId id = stack.back();
    stack.pop_back();
    if (!keep.insert(id).second) continue;
    if (auto r = loops.by_root.find(id); r != loops.by_root.end()) {
      stack.insert(stack.end(), r->second.deps.begin(), r->second.deps.end());
      continue;
    }
    const ScalarNode& n = graph.node(id);
    if (Arity(n.op) > 0) stack.push_back(n.a);
    if (Arity(n.op) > 1) stack.push_back(n.b);
  }
  for (NodeId id : scalars) {
    if (keep.count(id)) loops.scalars.push_back(id);
  }
  // Reductions that only another one's loop needs (none today) are dropped with it.
  for (auto it = loops.by_root.begin(); it != loops.by_root.end();) {
    it = keep.count(it->first) ? std::next(it) : loops.by_root.erase(it);
  }
  return loops;
}

std::size_t EmittedStatements(const ScalarGraph& graph, const VectorLoops& loops) {
  std::size_t count = 0;
  for (NodeId id : loops.scalars) {
    auto r = loops.by_root.find(id);
    if (r == loops.by_root.end()) {
      count += graph.node(id).op == ScalarOp::kState ? 0 : 1;
      continue;
    }
    count += r->second.terms.size();  // at most one statement per term ...
    for (const LoopRun& run : r->second.runs) {
      count -= run.count;  // ... but a loop's terms are its body
      count += run.body.nodes().size() + 1;
    }
  }
  return count;
}

ScalarNaming LoopNaming(const ScalarGraph& graph, const LoopRun& run, const std::string& grad) {
  ScalarNaming naming;
  naming.value = "e";
  naming.adjoint = "de";
  naming.temp = "e";
  const LoopRun* r = &run;
  const ScalarGraph* g = &graph;
  naming.state = [r, g](std::uint32_t i) -> std::string {
    const LoopLeaf& leaf = r->leaves[i];
    switch (leaf.kind) {
      case LoopLeaf::kIndexed:
        return IndexedText("s", leaf);
      case LoopLeaf::kColumn:
        if (AllEqual(leaf.values)) return CppDouble(leaf.values[0]);
        return fmt::format("detail::{}{}[k]", r->table_prefix, i);
      case LoopLeaf::kFixed:
        return ScalarOperandCpp(*g, leaf.fixed);
    }
    return "";
  };
  naming.grad = [r, g, grad](std::uint32_t i) -> std::string {
    const LoopLeaf& leaf = r->leaves[i];
    switch (leaf.kind) {
      case LoopLeaf::kIndexed:
        return IndexedText(grad.c_str(), leaf);
      case LoopLeaf::kColumn:
        return "";
      case LoopLeaf::kFixed: {
        const ScalarNode& n = g->node(leaf.fixed);
        if (n.op == ScalarOp::kConst) return "";
        if (n.op == ScalarOp::kState) return fmt::format("{}[{}]", grad, n.index);
        return fmt::format("d{}", leaf.fixed);
      }
    }
    return "";
  };
  return naming;
}

std::vector<std::string> ReductionForward(const ScalarGraph& graph, const Reduction& r) {
  std::vector<std::string> out;
  const std::string acc = ScalarOperandCpp(graph, r.root);
  out.push_back(fmt::format("double {} = {};  // a sum of {} terms, {} of them in loops", acc,
                            ScalarOperandCpp(graph, r.terms[0]), r.terms.size(), [&] {
                              std::size_t n = 0;
                              for (const LoopRun& run : r.runs) n += run.count;
                              return n;
                            }()));
  std::size_t run = 0;
  for (std::size_t j = 1; j < r.terms.size(); ++j) {
    if (run < r.runs.size() && r.runs[run].first == j) {
      const LoopRun& loop = r.runs[run++];
      const ScalarNaming naming = LoopNaming(graph, loop, "g");
      out.push_back(fmt::format("for (std::size_t k = 0; k < {}; ++k) {{", loop.count));
      for (NodeId id = 0; id < loop.body.nodes().size(); ++id) {
        const ScalarOp op = loop.body.node(id).op;
        if (op == ScalarOp::kConst || op == ScalarOp::kState) continue;
        out.push_back(fmt::format("  const double {} = {};",
                                  ScalarOperandCpp(loop.body, id, naming),
                                  ScalarExprCpp(loop.body, id, naming)));
      }
      out.push_back(
          fmt::format("  {} += {};", acc, ScalarOperandCpp(loop.body, loop.root, naming)));
      out.push_back("}");
      j += loop.count - 1;
      continue;
    }
    out.push_back(fmt::format("{} += {};", acc, ScalarOperandCpp(graph, r.terms[j])));
  }
  return out;
}

std::vector<std::string> ReductionTables(const Reduction& r) {
  std::vector<std::string> out;
  for (const LoopRun& run : r.runs) {
    for (std::size_t i = 0; i < run.leaves.size(); ++i) {
      const LoopLeaf& leaf = run.leaves[i];
      if (leaf.kind != LoopLeaf::kColumn || AllEqual(leaf.values)) continue;
      out.push_back(fmt::format("inline constexpr double {}{}[{}] = {{", run.table_prefix, i,
                                leaf.values.size()));
      std::string line = "   ";
      for (double v : leaf.values) {
        const std::string item = " " + CppDouble(v) + ",";
        if (line.size() + item.size() > 96) {
          out.push_back(line);
          line = "   ";
        }
        line += item;
      }
      out.push_back(line);
      out.push_back("};");
    }
  }
  return out;
}

}  // namespace tltl
