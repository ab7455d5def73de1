// The online monitor's plan: rho(phi, 0, e) after each new row e, from a fixed set of
// registers updated once per row (docs/codegen.md, "The online monitor", derives every
// update). A formula node is asked for one of four quantities as the window end e grows:
// its value at a fixed position k, the max or min of its values over positions [k, e], or its
// value at the last position e. min/max distribute over each other, so most nestings of the
// operators reduce to running maxima, running minima, values captured at fixed steps and
// one-row delays. Formulas outside that fragment get no plan (the header's monitor then keeps
// every row and re-evaluates the prefix; the banner says which).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model.h"

namespace tltl {

/// The monitor of one formula as straight-line C++ over the current row's atoms `pJ`, the
/// push index `e` (0 for the first row) and member registers.
struct MonitorPlan {
  bool constant = false;  // the formula is in the constant-memory fragment
  std::string why_not;    // otherwise: the first operator outside it
  struct Member {
    std::string name;
    std::string init;  // its value after reset()
  };
  std::vector<Member> members;
  std::vector<std::string> body;  // per push, after the atoms: locals and register updates
  std::vector<std::string> post;  // per push, at its end: the one-row delays
  std::string value;              // rho(phi, 0, e), before the NaN check
  std::string nan;                // true when a read state is NaN (`false` when none can be)
  bool uses_step = false;         // `e` appears in the text
};

/// Bounded windows over a temporal operand are monitored as one set of registers per step of
/// the window, up to this width.
inline constexpr std::int64_t kMaxMonitorWindow = 16;

/// Plans the monitor of the formula rooted at `root` (rho_max from the model).
MonitorPlan PlanMonitor(const Model& model, NodeId root);

}  // namespace tltl
