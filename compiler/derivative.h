// Symbolic differentiation of the arithmetic: reverse-mode (adjoint) code for the scalar DAG,
// emitted as straight-line C++ (one statement per partial derivative, children after parents),
// for the gradient kernels of codegen_grad.cc. docs/gradients.md lists the value each
// operation's partial derivative takes where the operation is not differentiable.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "model.h"

namespace tltl {

struct Reduction;  // reduction.h

/// How generated code spells the scalars: value and adjoint prefixes, temporaries' suffix,
/// and the text of a kState node's value and of its adjoint's target ("" drops it).
struct ScalarNaming {
  std::string value = "a", adjoint = "d", temp;
  std::function<std::string(std::uint32_t)> state;  // default: s[i]
  std::function<std::string(std::uint32_t)> grad;   // default: GRAD[i]
};

/// The C++ operand for scalar node `id` under `naming`.
std::string ScalarOperandCpp(const ScalarGraph& graph, NodeId id, const ScalarNaming& naming);
/// The C++ expression of node `id` under `naming`.
std::string ScalarExprCpp(const ScalarGraph& graph, NodeId id, const ScalarNaming& naming);

/// The C++ operand for scalar node `id`: a literal for a constant, `s[i]` for state component
/// i, `aID` for any other node (the name of its value in generated code).
std::string ScalarOperandCpp(const ScalarGraph& graph, NodeId id);

/// The C++ expression that computes node `id` from its operands (as the exact kernels do;
/// square roots as the header's `detail::scalar_sqrt`).
std::string ScalarExprCpp(const ScalarGraph& graph, NodeId id);

/// A seed of the reverse sweep: node `node` receives the adjoint `expr` (a C++ expression).
struct AdjointSeed {
  NodeId node = 0;
  std::string expr;
};

/// Straight-line C++ that adds to `grad[i]` the derivative of sum(seed_k * node_k) with
/// respect to state component i, for the nodes in `scalars` (children first, the nodes the
/// seeds need). The code first computes the forward values it needs (`const double aK = ...;`,
/// from the state row `s`), then one adjoint `dK` per node, propagated parents first. Partial
/// derivatives at points where an operation is not differentiable are finite (documented in
/// docs/gradients.md); min and max follow the operand the value took (the first on ties).
/// `reductions` (by root, may be null): the wide reductions among `scalars`, whose terms are
/// computed and differentiated in loops (reduction.h). `naming` spells the values (default:
/// `aK`, `dK`, `s[i]`, `grad[i]`).
std::vector<std::string> EmitAdjointCode(const ScalarGraph& graph,
                                         const std::vector<NodeId>& scalars,
                                         const std::vector<AdjointSeed>& seeds,
                                         const std::string& grad,
                                         const std::map<NodeId, Reduction>* reductions = nullptr,
                                         const ScalarNaming* naming = nullptr);

}  // namespace tltl
