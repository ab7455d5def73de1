// The horizon of every formula node: how many steps past its position its value can read.
// rho(phi, a, e) reads only the rows a .. min(e, a + H), and is the same for every e >= a + H,
// so a formula of finite horizon H has the value rho(phi, 0, n-1) = rho(phi, 0, min(n-1, H)):
// its kernels evaluate it on min(n, H + 1) rows (docs/codegen.md, "The horizon").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model.h"

namespace tltl {

/// The horizon of a node whose value can read every later row (under an unbounded F, G, U
/// or T): the value depends on the window's end however long the trajectory.
inline constexpr std::int64_t kInfiniteHorizon = INT64_MAX;

/// Horizons past this many steps count as infinite (so that sums of bounds cannot overflow;
/// bounds are at most 1e9 steps and formulas at most 1000 levels deep).
inline constexpr std::int64_t kMaxFiniteHorizon = std::int64_t{1} << 60;

/// a + b for horizons and bounds: infinite when either is or when the sum passes
/// kMaxFiniteHorizon.
std::int64_t HorizonSum(std::int64_t a, std::int64_t b);

/// The horizon of node `n`, given its operands' in `horizons` (by node id): 0 for atoms and
/// constants; `X p`: 1 + H(p); `F[l,h] p`, `G[l,h] p`: h + H(p);
/// `p U[l,h] q`: h + H(q) (the left operand is read on windows that end at t' <= a + h);
/// `!`, `&&`, `||`, `->`: the largest of their operands'; unbounded `F`, `G`, `U` and `T`:
/// kInfiniteHorizon.
std::int64_t NodeHorizon(const FormulaNode& n, const std::vector<std::int64_t>& horizons);

/// The horizon of every node of `graph`, by node id (children have smaller ids than parents).
std::vector<std::int64_t> FormulaHorizons(const FormulaGraph& graph);

/// "5 steps: reads rows 0..min(n-1, 5)" or "infinite: reads every row", for banners.
std::string DescribeHorizon(std::int64_t horizon);

}  // namespace tltl
