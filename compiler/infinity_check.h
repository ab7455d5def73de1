// The warning for formulas whose robustness can be infinite however long the trajectory:
// with `option rho_max` at its default (+inf), `true`, `false`, `X` on a window's last step
// and empty bounded windows are infinite, and `G X p` is -inf on every trajectory.
#pragma once

#include "diagnostics.h"
#include "model.h"

namespace tltl {

/// When `model.rho_max` is infinite, warns (at the formula's name) for every formula that
/// can evaluate to +inf or -inf on trajectories of any length. The analysis runs over window
/// lengths 1..K for each node (an over-approximation: a value is "possible" when the
/// recurrence allows it for some states), so a formula that is infinite only on short
/// trajectories (`X p` on one step, `F[5,9] p` on five) gets no warning.
void WarnInfiniteFormulas(const Model& model, Diagnostics& diags);

}  // namespace tltl
