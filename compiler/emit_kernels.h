// The printers of one formula's kernels: the exact single-trajectory kernel (and its work-
// memory form), the batch kernel, the generic evaluation with the gradient, smooth and
// smooth-gradient kernels, and the spec type. Each prints what the plan (lower.h) decided,
// through the one recurrence emitter (recurrence.h), with the names of the names table.
#pragma once

#include <string>

#include "code_writer.h"
#include "lower.h"
#include "model.h"
#include "names.h"

namespace tltl {

/// Which kernels a header holds (`tltlc emit --kernels`).
enum class KernelSet {
  kAll,    // exact, batch, gradient, smooth (the default)
  kExact,  // exact and batch only: a short header for rewards
  kGrad,   // exact, batch and the gradient kernels
};

struct FormulaKernels {
  const Model& model;
  const FormulaPlan& plan;
  const Names& names;
  const KernelNames& kn;
};

/// The key above a formula's kernels: its variables and the source text they stand for.
void PrintKey(const FormulaKernels& k, CodeWriter& code);
/// NAME (and NAME_work_size, the work-memory form) and NAME_batch from `value`'s plan (the
/// value kernels' own: LowerFormula), then the kernels over time from `k`'s.
void PrintExactKernels(const FormulaKernels& k, const FormulaKernels& value, CodeWriter& code);
/// detail::NAME_eval, NAME_grad_work_size and NAME_grad, and for KernelSet::kAll NAME_smooth
/// and NAME_smooth_grad.
void PrintGenericKernels(const FormulaKernels& k, CodeWriter& code, KernelSet set);
/// NAME_spec.
void PrintSpecType(const FormulaKernels& k, KernelSet set, CodeWriter& code);

}  // namespace tltl
