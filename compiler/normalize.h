// Normalization: chooses each atom's scale so that predicates are on one scale (the paper
// asks for this). The margin is enclosed by interval arithmetic over the declared state
// bounds and its width becomes the scale; `scale` in the source wins.
#pragma once

#include <vector>

#include "diagnostics.h"
#include "interval.h"
#include "model.h"

namespace tltl {

/// The interval of every scalar node over the bounds box (unbounded fields: whole line).
std::vector<Interval> ScalarIntervals(const Model& model);

/// Sets every atom's scale, margin range and scale kind; reports scales that are not finite
/// and positive (errors) and formulas that mix normalized and unnormalized atoms (warnings).
/// Returns false on errors.
bool Normalize(Model& model, Diagnostics& diags);

}  // namespace tltl
