// Reverse-mode differentiation of the scalar DAG. Each operation contributes the products of
// its adjoint with its partial derivatives to its operands' adjoints; the partials are written
// so that they are finite wherever the operation's value is (see docs/gradients.md):
//   abs'(0) = 0, sqrt'(0) = 0 (so norm and dist have gradient 0 at 0), log'(x <= 0) = 0,
//   d(a/b) = 0 for b = 0, atan2 at (0, 0): 0, pow: a non-finite partial becomes 0;
//   min/max pass the adjoint to the operand whose value they took (the first one on a tie).
#include "derivative.h"

#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "codegen.h"
#include "names.h"
#include "reduction.h"

namespace tltl {

namespace {

const ScalarNaming& DefaultNaming() {
  static const ScalarNaming naming;
  return naming;
}

}  // namespace

std::string ScalarOperandCpp(const ScalarGraph& graph, NodeId id) {
  return ScalarOperandCpp(graph, id, DefaultNaming());
}

std::string ScalarExprCpp(const ScalarGraph& graph, NodeId id) {
  return ScalarExprCpp(graph, id, DefaultNaming());
}

std::string ScalarOperandCpp(const ScalarGraph& graph, NodeId id, const ScalarNaming& naming) {
  const ScalarNode& n = graph.node(id);
  if (n.op == ScalarOp::kConst) return CppDouble(n.value);
  if (n.op == ScalarOp::kState) {
    return naming.state ? naming.state(n.index) : fmt::format("s[{}]", n.index);
  }
  if (naming.value == "a") return LocalName(Role::kArith, id);
  return fmt::format("{}{}", naming.value, id);
}

std::string ScalarExprCpp(const ScalarGraph& graph, NodeId id, const ScalarNaming& naming) {
  const ScalarNode& n = graph.node(id);
  std::string x = Arity(n.op) > 0 ? ScalarOperandCpp(graph, n.a, naming) : "";
  std::string y = Arity(n.op) > 1 ? ScalarOperandCpp(graph, n.b, naming) : "";
  // x - 0.0, x + (-0.0), x * 1.0 and x / 1.0 are x, bit for bit (for -0.0 and NaN too).
  auto is = [&](NodeId operand, double v) {
    return graph.IsConst(operand) && graph.ConstValue(operand) == v &&
           std::signbit(graph.ConstValue(operand)) == std::signbit(v);
  };
  if (Arity(n.op) == 2 &&
      ((n.op == ScalarOp::kSub && is(n.b, 0.0)) || (n.op == ScalarOp::kAdd && is(n.b, -0.0)) ||
       ((n.op == ScalarOp::kMul || n.op == ScalarOp::kDiv) && is(n.b, 1.0)))) {
    return x;
  }
  switch (n.op) {
    case ScalarOp::kConst:
    case ScalarOp::kState:
      return ScalarOperandCpp(graph, id, naming);
    case ScalarOp::kNeg:
      return "-" + x;
    case ScalarOp::kAdd:
      return x + " + " + y;
    case ScalarOp::kSub:
      return x + " - " + y;
    case ScalarOp::kMul:
      return x + " * " + y;
    case ScalarOp::kDiv:
      return x + " / " + y;
    case ScalarOp::kSquare:
      return x + " * " + x;
    case ScalarOp::kAbs:
      return "std::fabs(" + x + ")";
    case ScalarOp::kSqrt:  // std::sqrt's bits without its errno check (codegen.cc)
      return "detail::scalar_sqrt(" + x + ")";
    case ScalarOp::kExp:
      return "std::exp(" + x + ")";
    case ScalarOp::kLog:
      return "std::log(" + x + ")";
    case ScalarOp::kSin:
      return "std::sin(" + x + ")";
    case ScalarOp::kCos:
      return "std::cos(" + x + ")";
    case ScalarOp::kTan:
      return "std::tan(" + x + ")";
    case ScalarOp::kAtan2:
      return "std::atan2(" + x + ", " + y + ")";
    case ScalarOp::kMin:
      return "detail::min(" + x + ", " + y + ")";
    case ScalarOp::kMax:
      return "detail::max(" + x + ", " + y + ")";
    case ScalarOp::kPow:
      return "std::pow(" + x + ", " + y + ")";
    case ScalarOp::kTruth:  // ApplyOp's definition; NaN fails both tests and stays NaN
      return "(" + x + " > 0.5 ? " + y + " : (" + x + " <= 0.5 ? -" + y + " : " + x + "))";
  }
  return x;
}

namespace {

class AdjointEmitter {
 public:
  AdjointEmitter(const ScalarGraph& graph, const std::string& grad,
                 const std::map<NodeId, Reduction>* reductions, const ScalarNaming& naming)
      : g_(graph), grad_(grad), reductions_(reductions), naming_(naming) {}

  // The value of node `id` as an operand; records that the forward pass must compute it.
  std::string Val(NodeId id) {
    const ScalarNode& n = g_.node(id);
    if (n.op != ScalarOp::kConst && n.op != ScalarOp::kState) used_.insert(id);
    return ScalarOperandCpp(g_, id, naming_);
  }

  std::string Adj(NodeId id) const { return fmt::format("{}{}", naming_.adjoint, id); }
  std::string Temp(char kind, NodeId id) const {
    return fmt::format("{}{}{}", kind, naming_.temp, id);
  }

  // Adds `expr` (negated when `minus`) to the adjoint of `id`; constants take nothing.
  void Add(NodeId id, const std::string& expr, bool minus = false) {
    const ScalarNode& n = g_.node(id);
    if (n.op == ScalarOp::kConst || n.op == ScalarOp::kTruth) return;  // zero derivative
    const char* op = minus ? "-=" : "+=";
    if (n.op == ScalarOp::kState) {
      const std::string target =
          naming_.grad ? naming_.grad(n.index) : fmt::format("{}[{}]", grad_, n.index);
      if (!target.empty()) back_.push_back(fmt::format("{} {} {};", target, op, expr));
    } else {
      back_.push_back(fmt::format("{} {} {};", Adj(id), op, expr));
    }
  }

  const Reduction* FindReduction(NodeId id) const {
    if (reductions_ == nullptr) return nullptr;
    const auto it = reductions_->find(id);
    return it == reductions_->end() ? nullptr : &it->second;
  }

  // A wide reduction's reverse step: every term takes the chain's adjoint; the terms of a
  // loop are differentiated in a loop of their own (the template's adjoint code).
  void ReverseReduction(const Reduction& r) {
    const std::string d = Adj(r.root);
    std::size_t run = 0;
    for (std::size_t j = 0; j < r.terms.size(); ++j) {
      if (run < r.runs.size() && r.runs[run].first == j) {
        const LoopRun& loop = r.runs[run++];
        const ScalarNaming naming = LoopNaming(g_, loop, grad_);
        std::vector<NodeId> body;
        for (NodeId id = 0; id < loop.body.nodes().size(); ++id) body.push_back(id);
        AdjointEmitter inner(loop.body, grad_, nullptr, naming);
        const std::vector<std::string> lines = inner.Emit(body, {{loop.root, d}});
        back_.push_back(fmt::format("for (std::size_t k = 0; k < {}; ++k) {{", loop.count));
        for (const std::string& l : lines) back_.push_back("  " + l);
        back_.push_back("}");
        for (const LoopLeaf& leaf : loop.leaves) {  // the loop reads their values
          if (leaf.kind == LoopLeaf::kFixed) Val(leaf.fixed);
        }
        j += loop.count - 1;
        continue;
      }
      Add(r.terms[j], d);
    }
  }

  // The reverse step of node `id`, whose adjoint is `d<id>`.
  void Reverse(NodeId id) {
    const ScalarNode& n = g_.node(id);
    if (const Reduction* r = FindReduction(id)) {
      ReverseReduction(*r);
      return;
    }
    std::string d = Adj(id);
    const NodeId a = n.a, b = n.b;
    switch (n.op) {
      case ScalarOp::kConst:
      case ScalarOp::kState:
      case ScalarOp::kTruth:  // a step: its derivative is zero (it has no adjoint)
        return;
      case ScalarOp::kNeg:
        Add(a, d, true);
        return;
      case ScalarOp::kAdd:
        Add(a, d);
        Add(b, d);
        return;
      case ScalarOp::kSub:
        Add(a, d);
        Add(b, d, true);
        return;
      case ScalarOp::kMul:
        if (!g_.IsConst(a)) Add(a, d + " * " + Val(b));
        if (!g_.IsConst(b)) Add(b, d + " * " + Val(a));
        return;
      case ScalarOp::kDiv: {
        std::string y = Val(b);
        Add(a, fmt::format("({0} != 0.0 ? {1} / {0} : 0.0)", y, d));
        if (!g_.IsConst(b)) {
          Add(b, fmt::format("({0} != 0.0 ? {1} * {2} / {0} : 0.0)", y, d, Val(id)), true);
        }
        return;
      }
      case ScalarOp::kSquare:
        Add(a, fmt::format("2.0 * {} * {}", Val(a), d));
        return;
      case ScalarOp::kAbs: {
        std::string x = Val(a);
        Add(a, fmt::format("({0} > 0.0 ? {1} : {0} < 0.0 ? -{1} : 0.0)", x, d));
        return;
      }
      case ScalarOp::kSqrt: {
        std::string y = Val(id);
        Add(a, fmt::format("({0} > 0.0 ? 0.5 * {1} / {0} : 0.0)", y, d));
        return;
      }
      case ScalarOp::kExp:
        Add(a, d + " * " + Val(id));
        return;
      case ScalarOp::kLog: {
        std::string x = Val(a);
        Add(a, fmt::format("({0} > 0.0 ? {1} / {0} : 0.0)", x, d));
        return;
      }
      case ScalarOp::kSin:
        Add(a, fmt::format("{} * std::cos({})", d, Val(a)));
        return;
      case ScalarOp::kCos:
        Add(a, fmt::format("{} * std::sin({})", d, Val(a)), true);
        return;
      case ScalarOp::kTan: {
        std::string y = Val(id);
        Add(a, fmt::format("{} * (1.0 + {} * {})", d, y, y));
        return;
      }
      case ScalarOp::kAtan2: {
        // d atan2(y, x) = (x dy - y dx) / (x^2 + y^2); 0 at the origin.
        std::string y = Val(a), x = Val(b);
        std::string r = Temp('r', id);
        back_.push_back(fmt::format("const double {} = {} * {} + {} * {};", r, y, y, x, x));
        Add(a, fmt::format("({0} > 0.0 ? {1} * {2} / {0} : 0.0)", r, d, x));
        Add(b, fmt::format("({0} > 0.0 ? {1} * {2} / {0} : 0.0)", r, d, y), true);
        return;
      }
      case ScalarOp::kMin:
      case ScalarOp::kMax: {
        // The value is b when b is strictly smaller (larger), else a: ties go to a.
        std::string x = Val(a), y = Val(b);
        std::string t = Temp('t', id);
        back_.push_back(
            fmt::format("const bool {} = {} {} {};", t, y, n.op == ScalarOp::kMin ? "<" : ">", x));
        Add(a, fmt::format("({} ? 0.0 : {})", t, d));
        Add(b, fmt::format("({} ? {} : 0.0)", t, d));
        return;
      }
      case ScalarOp::kPow: {
        std::string x = Val(a), y = Val(b);
        if (!g_.IsConst(a)) {
          std::string p = Temp('q', id);
          back_.push_back(
              fmt::format("const double {} = {} * std::pow({}, {} - 1.0);", p, y, x, y));
          Add(a, fmt::format("(std::isfinite({0}) ? {1} * {0} : 0.0)", p, d));
        }
        if (!g_.IsConst(b)) {
          Add(b, fmt::format("({0} > 0.0 ? {1} * {2} * std::log({0}) : 0.0)", x, d, Val(id)));
        }
        return;
      }
    }
  }

  std::vector<std::string> Emit(const std::vector<NodeId>& scalars,
                                const std::vector<AdjointSeed>& seeds) {
    std::vector<std::string> adjoints;
    for (NodeId id : scalars) {
      const ScalarOp op = g_.node(id).op;
      if (op != ScalarOp::kConst && op != ScalarOp::kState && op != ScalarOp::kTruth) {
        adjoints.push_back(fmt::format("double {} = 0.0;", Adj(id)));
      }
    }
    for (const AdjointSeed& s : seeds) Add(s.node, s.expr);
    for (std::size_t k = scalars.size(); k-- > 0;) Reverse(scalars[k]);
    // The forward values the partials read, and the values those need.
    std::set<NodeId> need = used_;
    for (std::size_t k = scalars.size(); k-- > 0;) {
      NodeId id = scalars[k];
      if (!need.count(id)) continue;
      const ScalarNode& n = g_.node(id);
      if (const Reduction* r = FindReduction(id)) {  // its loops and terms
        for (NodeId c : r->deps) {
          const ScalarOp op = g_.node(c).op;
          if (op != ScalarOp::kConst && op != ScalarOp::kState) need.insert(c);
        }
        continue;
      }
      for (NodeId c : {n.a, n.b}) {
        if (c == n.b && Arity(n.op) < 2) break;
        if (Arity(n.op) == 0) break;
        const ScalarOp op = g_.node(c).op;
        if (op != ScalarOp::kConst && op != ScalarOp::kState) need.insert(c);
      }
    }
    std::vector<std::string> out;
    for (NodeId id : scalars) {
      if (!need.count(id)) continue;
      if (const Reduction* r = FindReduction(id)) {
        const std::vector<std::string> lines = ReductionForward(g_, *r);
        out.insert(out.end(), lines.begin(), lines.end());
      } else {
        out.push_back(fmt::format("const double {} = {};", ScalarOperandCpp(g_, id, naming_),
                                  ScalarExprCpp(g_, id, naming_)));
      }
    }
    out.insert(out.end(), adjoints.begin(), adjoints.end());
    out.insert(out.end(), back_.begin(), back_.end());
    return out;
  }

 private:
  const ScalarGraph& g_;
  std::string grad_;
  const std::map<NodeId, Reduction>* reductions_;
  const ScalarNaming& naming_;
  std::set<NodeId> used_;
  std::vector<std::string> back_;
};

}  // namespace

std::vector<std::string> EmitAdjointCode(const ScalarGraph& graph,
                                         const std::vector<NodeId>& scalars,
                                         const std::vector<AdjointSeed>& seeds,
                                         const std::string& grad,
                                         const std::map<NodeId, Reduction>* reductions,
                                         const ScalarNaming* naming) {
  AdjointEmitter e(graph, grad, reductions, naming ? *naming : DefaultNaming());
  return e.Emit(scalars, seeds);
}

}  // namespace tltl
