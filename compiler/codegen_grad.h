// The gradient and smooth kernels of a formula (docs/gradients.md): NAME_grad (the exact
// robustness and its subgradient), NAME_smooth and NAME_smooth_grad (every min/max of the
// recurrences replaced by a log-sum-exp soft-min/max of temperature beta), NAME_grad_work_size.
// codegen.cc calls these hooks; the lines they return go into the header as they are.
#pragma once

#include <string>
#include <vector>

#include "model.h"

namespace tltl {

/// The helpers of the gradient kernels, for `namespace detail` of a header (emitted once).
std::vector<std::string> GradHelperLines();

/// The gradient and smooth kernels of `def`, for namespace `ns` (top level of the namespace).
std::vector<std::string> GradKernelLines(const Model& model, const FormulaDef& def,
                                         const std::string& ns);

/// The members of `NAME_spec` for these kernels (unindented; the caller indents them).
std::vector<std::string> GradSpecLines(const FormulaDef& def, const std::string& ns);

}  // namespace tltl
