// The human-readable summary `tltlc check` prints for a spec that compiles.
#pragma once

#include <string>

#include "model.h"

namespace tltl {

/// The spec's formulas, its atoms with margin intervals and scales, and its state layout.
std::string Summarize(const Model& model);

/// A double in shortest round-trip form: `5`, `0.1`, `inf`, `-inf`.
std::string FormatNumber(double v);

}  // namespace tltl
