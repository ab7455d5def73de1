// Which infinities each formula node can take, by window length: bit kPlus when +rho_max is
// possible, kMinus when -rho_max is. min and max combine them; F, G, U and T aggregate
// their operands over ranges of lengths, answered from prefix counts.
#include "infinity_check.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <fmt/format.h>

namespace tltl {

namespace {

using Bits = std::uint8_t;
constexpr Bits kPlus = 1, kMinus = 2;

Bits Swap(Bits b) { return static_cast<Bits>(((b & kPlus) << 1) | ((b & kMinus) >> 1)); }
// min is -inf when either is, +inf only when both are; max the other way round.
Bits Min(Bits x, Bits y) { return static_cast<Bits>(((x | y) & kMinus) | (x & y & kPlus)); }
Bits Max(Bits x, Bits y) { return Swap(Min(Swap(x), Swap(y))); }

// Longest window length analyzed; longer windows behave like it (the per-length values
// settle once a length exceeds the formula's bounds and depth).
constexpr std::int64_t kMaxLength = 4096;
constexpr double kMaxCells = 1 << 21;  // about 19 MB of tables at most

// A node's bits for window lengths 1..K, with prefix counts for range questions.
struct Lengths {
  std::vector<Bits> bits;                 // [L], L = 1..K (index 0 unused)
  std::vector<std::int32_t> plus, minus;  // number of lengths <= L with the bit
  // Whether some length in [lo, hi] allows +inf / every length in [lo, hi] allows -inf
  // (an empty range: false / true).
  bool AnyPlus(std::int64_t lo, std::int64_t hi) const {
    lo = std::max<std::int64_t>(lo, 1);
    return lo <= hi && plus[hi] - plus[lo - 1] > 0;
  }
  bool AllMinus(std::int64_t lo, std::int64_t hi) const {
    lo = std::max<std::int64_t>(lo, 1);
    return lo > hi || minus[hi] - minus[lo - 1] == hi - lo + 1;
  }
  bool AnyMinus(std::int64_t lo, std::int64_t hi) const {
    lo = std::max<std::int64_t>(lo, 1);
    return lo <= hi && minus[hi] - minus[lo - 1] > 0;
  }
  bool AllPlus(std::int64_t lo, std::int64_t hi) const {
    lo = std::max<std::int64_t>(lo, 1);
    return lo > hi || plus[hi] - plus[lo - 1] == hi - lo + 1;
  }
  void Count() {
    plus.assign(bits.size(), 0);
    minus.assign(bits.size(), 0);
    for (std::size_t l = 1; l < bits.size(); ++l) {
      plus[l] = plus[l - 1] + ((bits[l] & kPlus) ? 1 : 0);
      minus[l] = minus[l - 1] + ((bits[l] & kMinus) ? 1 : 0);
    }
  }
};

// F (max) or G (min) over child lengths [lo, hi]; `empty` when the range is empty.
Bits Aggregate(const Lengths& c, bool max, std::int64_t lo, std::int64_t hi) {
  if (std::max<std::int64_t>(lo, 1) > hi) return max ? kMinus : kPlus;
  if (max) {
    return static_cast<Bits>((c.AnyPlus(lo, hi) ? kPlus : 0) | (c.AllMinus(lo, hi) ? kMinus : 0));
  }
  return static_cast<Bits>((c.AnyMinus(lo, hi) ? kMinus : 0) | (c.AllPlus(lo, hi) ? kPlus : 0));
}

// The first d >= 1 for which `pred(length d + 1)` holds, or K + 1.
template <typename Pred>
std::int64_t FirstLength(std::int64_t k, Pred pred) {
  for (std::int64_t d = 1; d + 1 <= k; ++d) {
    if (pred(d + 1)) return d;
  }
  return k + 1;
}

// Where before(d) of p U q / p T q can be infinite (before(d) is the min (U) or max (T) of p
// over lengths [2, d + 1]; before(0) is +inf for U, -inf for T). U: +inf for d <= plus,
// -inf for d >= minus. T: +inf for d >= plus, -inf for d <= minus.
struct Before {
  std::int64_t plus, minus;
};

Before BeforeOf(const Lengths& p, bool until, std::int64_t k) {
  if (until) {
    return {FirstLength(k, [&](std::int64_t l) { return !(p.bits[l] & kPlus); }) - 1,
            FirstLength(k, [&](std::int64_t l) { return (p.bits[l] & kMinus) != 0; })};
  }
  return {FirstLength(k, [&](std::int64_t l) { return (p.bits[l] & kPlus) != 0; }),
          FirstLength(k, [&](std::int64_t l) { return !(p.bits[l] & kMinus); }) - 1};
}

// p U[lo,hi] q and p T q at window length L: the max over t' = a + d, d in [lo, min(hi, L-1)],
// of min(q at length L - d, before(d)).
Bits UntilOrThen(const Lengths& q, const Before& before, bool until, std::int64_t lo,
                 std::int64_t hi, std::int64_t len) {
  std::int64_t top = std::min(hi, len - 1);
  if (lo > top) return kMinus;
  Bits result = 0;
  if (until) {
    // +inf: some d <= before.plus with q +inf at L - d.
    std::int64_t d_hi = std::min(top, before.plus);
    if (lo <= d_hi && q.AnyPlus(len - d_hi, len - lo)) result |= kPlus;
    // -inf: every d in [lo, top] below before.minus has q -inf at L - d.
    std::int64_t m_hi = std::min(top, before.minus - 1);
    if (q.AllMinus(len - m_hi, len - lo)) result |= kMinus;
  } else {
    // d = 0 is min(q, -inf) = -inf; +inf needs some d >= max(1, before.plus) with q +inf.
    std::int64_t p_lo = std::max<std::int64_t>(1, before.plus);
    if (p_lo <= top && q.AnyPlus(len - top, len - p_lo)) result |= kPlus;
    // -inf: every d in [1, top] beyond before.minus has q -inf at L - d.
    std::int64_t m_lo = std::max<std::int64_t>(1, before.minus + 1);
    if (q.AllMinus(len - top, len - m_lo)) result |= kMinus;
  }
  return result;
}

}  // namespace

void WarnInfiniteFormulas(const Model& model, Diagnostics& diags) {
  if (std::isfinite(model.rho_max) || model.outputs.empty()) return;
  const auto& nodes = model.formulas.nodes();
  // Lengths beyond the bounds and the depth settle: K = 2 + the sum of the bounds' reach.
  std::int64_t reach = 2;
  for (const FormulaNode& n : nodes) {
    if (!IsTemporal(n.op)) continue;
    std::int64_t step = 1 + (n.bounded ? std::min(n.hi, kMaxLength) : 0);
    reach = std::min(kMaxLength, reach + step);
  }
  const double per_node = kMaxCells / static_cast<double>(std::max<std::size_t>(nodes.size(), 1));
  const std::int64_t k =
      std::max<std::int64_t>(8, std::min<std::int64_t>(reach, static_cast<std::int64_t>(per_node)));
  std::vector<Lengths> at(nodes.size());
  for (std::size_t id = 0; id < nodes.size(); ++id) {
    const FormulaNode& n = nodes[id];
    Lengths& out = at[id];
    out.bits.assign(static_cast<std::size_t>(k) + 1, 0);
    const bool until = n.op == FormulaOp::kUntil;
    Before before{};
    if (until || n.op == FormulaOp::kThen) before = BeforeOf(at[n.a], until, k);
    for (std::int64_t len = 1; len <= k; ++len) {
      Bits b = 0;
      switch (n.op) {
        case FormulaOp::kTrue:
          b = kPlus;
          break;
        case FormulaOp::kFalse:
          b = kMinus;
          break;
        case FormulaOp::kAtom:  // a Boolean field is +-rho_max; a comparison is finite
          if (model.atoms[n.a].boolean) b = kPlus | kMinus;
          break;
        case FormulaOp::kNot:
          b = Swap(at[n.a].bits[len]);
          break;
        case FormulaOp::kAnd:
          b = Min(at[n.a].bits[len], at[n.b].bits[len]);
          break;
        case FormulaOp::kOr:
          b = Max(at[n.a].bits[len], at[n.b].bits[len]);
          break;
        case FormulaOp::kImplies:
          b = Max(Swap(at[n.a].bits[len]), at[n.b].bits[len]);
          break;
        case FormulaOp::kNext:
          b = len == 1 ? kMinus : at[n.a].bits[len - 1];
          break;
        case FormulaOp::kEventually:
        case FormulaOp::kAlways: {
          // t = a + d, d in [lo, min(hi, L-1)]: child lengths [L - min(hi, L-1), L - lo].
          std::int64_t lo = n.bounded ? n.lo : 0;
          std::int64_t hi = n.bounded ? std::min(n.hi, len - 1) : len - 1;
          b = lo > hi ? (n.op == FormulaOp::kEventually ? kMinus : kPlus)
                      : Aggregate(at[n.a], n.op == FormulaOp::kEventually, len - hi, len - lo);
          break;
        }
        case FormulaOp::kUntil:
        case FormulaOp::kThen: {
          std::int64_t lo = until && n.bounded ? n.lo : 0;
          std::int64_t hi = until && n.bounded ? n.hi : len - 1;
          b = UntilOrThen(at[n.b], before, until, lo, hi, len);
          break;
        }
      }
      out.bits[len] = b;
    }
    out.Count();
  }
  for (const FormulaDef& f : model.outputs) {
    Bits b = at[f.root].bits[k];
    if (!b) continue;
    const char* which = b == (kPlus | kMinus) ? "+inf or -inf" : b == kPlus ? "+inf" : "-inf";
    diags.Warning(
        f.range, fmt::format("formula `{}` can evaluate to {} however long the trajectory: "
                             "with `option rho_max` at its default (inf), `true`, `false`, Boolean "
                             "fields, `X` on a window's last step and empty bounded windows are "
                             "infinite; set a finite `option rho_max`",
                             f.name, which));
  }
}

}  // namespace tltl
