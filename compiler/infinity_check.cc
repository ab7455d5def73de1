// Which infinities each formula node can take, by window length: bit kPlus when +rho_max is
// possible, kMinus when -rho_max is. min and max combine them; F, G, U and T aggregate
// their operands over ranges of lengths, answered from prefix counts. Past operators are the
// mirror: they are indexed by the distance from the window's start (t - a + 1) instead, and Y,
// O, H and S aggregate over distances as X, F, G and U do over lengths. Where the two kinds
// meet (a past operand of a future operator, or the other way round), the operand is read at
// the index of the same position in a trajectory of K steps evaluated from step 0 (length L
// is distance K - L + 1): exact on the window [0, K-1]. Inside the left operand of U, T or S
// the windows are shorter, and the operand's bits at every index are taken instead (an over-
// approximation, which can only add warnings).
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

// How a node's bits are indexed: by window length, or by the distance from the window's
// start. Past operators use distances, future ones lengths; a Boolean operator uses distances
// when every temporal operand does.
enum class Index { kLength, kDistance };

// The same bits indexed the other way (index x is index k + 1 - x), or, with `any`, the bits
// of every index at each one.
Lengths Reflect(const Lengths& in, std::int64_t k, bool any) {
  Bits all = 0;
  for (std::int64_t x = 1; x <= k; ++x) all |= in.bits[x];
  Lengths out;
  out.bits.assign(static_cast<std::size_t>(k) + 1, 0);
  for (std::int64_t x = 1; x <= k; ++x) out.bits[x] = any ? all : in.bits[k + 1 - x];
  out.Count();
  return out;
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
  // The nodes read on truncated windows: in the left operand of a U, T or S (parents first).
  std::vector<bool> truncated(nodes.size(), false);
  for (std::size_t id = nodes.size(); id-- > 0;) {
    const FormulaNode& n = nodes[id];
    if (IsLeaf(n.op)) continue;
    const bool left = n.op == FormulaOp::kUntil || n.op == FormulaOp::kThen ||
                      n.op == FormulaOp::kSince || n.op == FormulaOp::kSinceThen;
    if (truncated[id] || left) truncated[n.a] = true;
    if (truncated[id] && IsBinary(n.op)) truncated[n.b] = true;
  }
  std::vector<Lengths> indexed(nodes.size());
  std::vector<Index> index(nodes.size(), Index::kLength);
  for (std::size_t id = 0; id < nodes.size(); ++id) {
    const FormulaNode& n = nodes[id];
    const int operands = IsLeaf(n.op) ? 0 : IsBinary(n.op) ? 2 : 1;
    Index mine = IsPast(n.op) ? Index::kDistance : Index::kLength;
    if (!IsTemporal(n.op) && operands > 0) {
      bool distances = n.past;
      for (int i = 0; i < operands; ++i) {
        const FormulaNode& c = nodes[i == 0 ? n.a : n.b];
        if (c.temporal && index[i == 0 ? n.a : n.b] != Index::kDistance) distances = false;
      }
      if (distances) mine = Index::kDistance;
    }
    index[id] = mine;
    // The operands' bits as this node reads them, by its index (a state formula's bits are
    // the same at every index).
    std::vector<Lengths> at(2);
    for (int i = 0; i < operands; ++i) {
      const NodeId c = i == 0 ? n.a : n.b;
      const bool same = !nodes[c].temporal || index[c] == mine;
      at[i] = same ? indexed[c] : Reflect(indexed[c], k, truncated[c]);
    }
    Lengths& out = indexed[id];
    out.bits.assign(static_cast<std::size_t>(k) + 1, 0);
    const bool until = n.op == FormulaOp::kUntil || n.op == FormulaOp::kSince;
    Before before{};
    if (until || n.op == FormulaOp::kThen || n.op == FormulaOp::kSinceThen) {
      before = BeforeOf(at[0], until, k);
    }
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
          b = Swap(at[0].bits[len]);
          break;
        case FormulaOp::kAnd:
          b = Min(at[0].bits[len], at[1].bits[len]);
          break;
        case FormulaOp::kOr:
          b = Max(at[0].bits[len], at[1].bits[len]);
          break;
        case FormulaOp::kImplies:
          b = Max(Swap(at[0].bits[len]), at[1].bits[len]);
          break;
        case FormulaOp::kNext:      // `len` is the window's length
        case FormulaOp::kPrevious:  // the distance from the window's start
          b = len == 1 ? kMinus : at[0].bits[len - 1];
          break;
        case FormulaOp::kEventually:
        case FormulaOp::kAlways:
        case FormulaOp::kOnce:
        case FormulaOp::kHistorically: {
          // t = a + d, d in [lo, min(hi, L-1)]: child lengths [L - min(hi, L-1), L - lo].
          std::int64_t lo = n.bounded ? n.lo : 0;
          std::int64_t hi = n.bounded ? std::min(n.hi, len - 1) : len - 1;
          // O/H: t' = t - d, the same range of child distances.
          const bool max = n.op == FormulaOp::kEventually || n.op == FormulaOp::kOnce;
          b = lo > hi ? (max ? kMinus : kPlus) : Aggregate(at[0], max, len - hi, len - lo);
          break;
        }
        case FormulaOp::kUntil:
        case FormulaOp::kSince:  // t' = t - d, p at distances [2, d + 1] from t'
        case FormulaOp::kThen:
        case FormulaOp::kSinceThen: {  // (only a time mirror has it, model.h)
          std::int64_t lo = until && n.bounded ? n.lo : 0;
          std::int64_t hi = until && n.bounded ? n.hi : len - 1;
          b = UntilOrThen(at[1], before, until, lo, hi, len);
          break;
        }
      }
      out.bits[len] = b;
    }
    out.Count();
  }
  for (const FormulaDef& f : model.outputs) {
    // The value is rho(root, 0, 0, N-1): length N, distance 1.
    Bits b = indexed[f.root].bits[index[f.root] == Index::kDistance ? 1 : k];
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
