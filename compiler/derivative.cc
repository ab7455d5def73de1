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

namespace tltl {

std::string ScalarOperandCpp(const ScalarGraph& graph, NodeId id) {
  const ScalarNode& n = graph.node(id);
  if (n.op == ScalarOp::kConst) return CppDouble(n.value);
  if (n.op == ScalarOp::kState) return fmt::format("s[{}]", n.index);
  return LocalName(Role::kArith, id);
}

std::string ScalarExprCpp(const ScalarGraph& graph, NodeId id) {
  const ScalarNode& n = graph.node(id);
  std::string x = Arity(n.op) > 0 ? ScalarOperandCpp(graph, n.a) : "";
  std::string y = Arity(n.op) > 1 ? ScalarOperandCpp(graph, n.b) : "";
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
      return ScalarOperandCpp(graph, id);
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
  }
  return x;
}

namespace {

class AdjointEmitter {
 public:
  AdjointEmitter(const ScalarGraph& graph, const std::string& grad) : g_(graph), grad_(grad) {}

  // The value of node `id` as an operand; records that the forward pass must compute it.
  std::string Val(NodeId id) {
    const ScalarNode& n = g_.node(id);
    if (n.op != ScalarOp::kConst && n.op != ScalarOp::kState) used_.insert(id);
    return ScalarOperandCpp(g_, id);
  }

  // Adds `expr` (negated when `minus`) to the adjoint of `id`; constants take nothing.
  void Add(NodeId id, const std::string& expr, bool minus = false) {
    const ScalarNode& n = g_.node(id);
    if (n.op == ScalarOp::kConst) return;
    const char* op = minus ? "-=" : "+=";
    if (n.op == ScalarOp::kState) {
      back_.push_back(fmt::format("{}[{}] {} {};", grad_, n.index, op, expr));
    } else {
      back_.push_back(fmt::format("d{} {} {};", id, op, expr));
    }
  }

  // The reverse step of node `id`, whose adjoint is `d<id>`.
  void Reverse(NodeId id) {
    const ScalarNode& n = g_.node(id);
    std::string d = fmt::format("d{}", id);
    const NodeId a = n.a, b = n.b;
    switch (n.op) {
      case ScalarOp::kConst:
      case ScalarOp::kState:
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
        std::string r = fmt::format("r{}", id);
        back_.push_back(fmt::format("const double {} = {} * {} + {} * {};", r, y, y, x, x));
        Add(a, fmt::format("({0} > 0.0 ? {1} * {2} / {0} : 0.0)", r, d, x));
        Add(b, fmt::format("({0} > 0.0 ? {1} * {2} / {0} : 0.0)", r, d, y), true);
        return;
      }
      case ScalarOp::kMin:
      case ScalarOp::kMax: {
        // The value is b when b is strictly smaller (larger), else a: ties go to a.
        std::string x = Val(a), y = Val(b);
        std::string t = fmt::format("t{}", id);
        back_.push_back(
            fmt::format("const bool {} = {} {} {};", t, y, n.op == ScalarOp::kMin ? "<" : ">", x));
        Add(a, fmt::format("({} ? 0.0 : {})", t, d));
        Add(b, fmt::format("({} ? {} : 0.0)", t, d));
        return;
      }
      case ScalarOp::kPow: {
        std::string x = Val(a), y = Val(b);
        if (!g_.IsConst(a)) {
          std::string p = fmt::format("q{}", id);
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
      if (op != ScalarOp::kConst && op != ScalarOp::kState) {
        adjoints.push_back(fmt::format("double d{} = 0.0;", id));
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
      for (NodeId c : {n.a, n.b}) {
        if (c == n.b && Arity(n.op) < 2) break;
        if (Arity(n.op) == 0) break;
        const ScalarOp op = g_.node(c).op;
        if (op != ScalarOp::kConst && op != ScalarOp::kState) need.insert(c);
      }
    }
    std::vector<std::string> out;
    for (NodeId id : scalars) {
      if (need.count(id)) {
        out.push_back(fmt::format("const double a{} = {};", id, ScalarExprCpp(g_, id)));
      }
    }
    out.insert(out.end(), adjoints.begin(), adjoints.end());
    out.insert(out.end(), back_.begin(), back_.end());
    return out;
  }

 private:
  const ScalarGraph& g_;
  std::string grad_;
  std::set<NodeId> used_;
  std::vector<std::string> back_;
};

}  // namespace

std::vector<std::string> EmitAdjointCode(const ScalarGraph& graph,
                                         const std::vector<NodeId>& scalars,
                                         const std::vector<AdjointSeed>& seeds,
                                         const std::string& grad) {
  AdjointEmitter e(graph, grad);
  return e.Emit(scalars, seeds);
}

}  // namespace tltl
