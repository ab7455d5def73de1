// The reference interpreter. Each case below is one line of the semantics; min and max
// propagate NaN so that a NaN state can never produce a finite robustness.
#include "interpreter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tltl {

namespace {

double Min(double a, double b) { return ApplyOp(ScalarOp::kMin, a, b); }
double Max(double a, double b) { return ApplyOp(ScalarOp::kMax, a, b); }

}  // namespace

std::vector<double> EvalScalars(const Model& model, const double* row) {
  const auto& nodes = model.arith.nodes();
  std::vector<double> v(nodes.size());
  for (std::size_t id = 0; id < nodes.size(); ++id) {
    const ScalarNode& n = nodes[id];
    switch (n.op) {
      case ScalarOp::kConst:
        v[id] = n.value;
        break;
      case ScalarOp::kState:
        v[id] = row[n.index];
        break;
      default:
        v[id] = ApplyOp(n.op, v[n.a], Arity(n.op) > 1 ? v[n.b] : 0);
        break;
    }
  }
  return v;
}

Interpreter::Interpreter(const Model& model, const double* states, std::size_t n)
    : model_(model), n_(n), rho_max_(model.rho_max) {
  const std::size_t nodes = model.formulas.nodes().size();
  // Dense tables are quicker, but allocate (n+1)^2 slots for every node they touch: only
  // while all of them together stay small. Otherwise memory grows with what is evaluated.
  const double slots =
      static_cast<double>(nodes) * static_cast<double>(n + 1) * static_cast<double>(n + 1);
  dense_ = slots <= kMaxDenseSlots;
  if (dense_) {
    dense_values_.resize(nodes);
    dense_known_.resize(nodes);
  }
  memo_.resize(nodes);
  atoms_.resize(model.atoms.size() * n);
  for (std::size_t t = 0; t < n; ++t) {
    std::vector<double> v = EvalScalars(model, states + t * model.state_dim);
    for (std::size_t i = 0; i < model.atoms.size(); ++i) {
      atoms_[i * n + t] = v[model.atoms[i].margin] / model.atoms[i].scale;
    }
  }
}

double Interpreter::Robustness(NodeId formula) {
  if (n_ == 0) return std::numeric_limits<double>::quiet_NaN();
  return Rho(formula, 0, 0, static_cast<std::int64_t>(n_) - 1);
}

double Interpreter::Robustness(NodeId formula, std::size_t a, std::size_t e) {
  return RobustnessAt(formula, a, a, e);
}

double Interpreter::RobustnessAt(NodeId formula, std::size_t t, std::size_t a, std::size_t e) {
  return Rho(formula, static_cast<std::int64_t>(t), static_cast<std::int64_t>(a),
             static_cast<std::int64_t>(e));
}

std::vector<double> Interpreter::Signal(NodeId formula) {
  std::vector<double> out(n_);
  for (std::size_t t = 0; t < n_; ++t) out[t] = Robustness(formula, t, n_ - 1);
  return out;
}

std::vector<double> Interpreter::Prefix(NodeId formula) {
  std::vector<double> out(n_);
  for (std::size_t t = 0; t < n_; ++t) out[t] = Robustness(formula, 0, t);
  return out;
}

Witness Interpreter::Explain(NodeId formula) {
  Witness w;
  if (n_ == 0 || std::isnan(Robustness(formula))) return w;
  Follow(formula, 0, 0, static_cast<std::int64_t>(n_) - 1, false, w);
  return w;
}

namespace {

// The positions a temporal operator's operand is read at, at position t of [a, e]: the
// future operators look at [t + lo, min(t + hi, e)] (unbounded: [t, e]), the past ones at
// [max(t - hi, a), t - lo] (unbounded: [a, t]). Empty when from > to.
struct Range {
  std::int64_t from, to;
};

Range OperandRange(const FormulaNode& n, std::int64_t t, std::int64_t a, std::int64_t e) {
  if (IsPast(n.op)) {
    if (!n.bounded) return {a, t};
    return {std::max(t - n.hi, a), t - n.lo};
  }
  if (!n.bounded) return {t, e};
  return {t + n.lo, std::min(t + n.hi, e)};
}

}  // namespace

// The same choices as Compute, replayed: at each min/max the operand whose value the result
// took (the first of equal ones), until an atom or a constant.
void Interpreter::Follow(NodeId id, std::int64_t t, std::int64_t a, std::int64_t e, bool negated,
                         Witness& w) {
  const FormulaNode& n = model_.formulas.node(id);
  w.path.push_back(id);
  const double value = Rho(id, t, a, e);
  auto pick = [&](NodeId x, bool neg, NodeId y, bool yneg) {
    const double vx = neg ? -Rho(x, t, a, e) : Rho(x, t, a, e);
    if (vx == value) return Follow(x, t, a, e, negated != neg, w);
    Follow(y, t, a, e, negated != yneg, w);
  };
  Range r = OperandRange(n, t, a, e);
  switch (n.op) {
    case FormulaOp::kTrue:
    case FormulaOp::kFalse:
      return;
    case FormulaOp::kAtom:
      w.found = true;
      w.atom = n.a;
      w.step = static_cast<std::size_t>(t);
      w.negated = negated;
      return;
    case FormulaOp::kNot:
      return Follow(n.a, t, a, e, !negated, w);
    case FormulaOp::kAnd:
    case FormulaOp::kOr:
      return pick(n.a, false, n.b, false);
    case FormulaOp::kImplies:
      return pick(n.a, true, n.b, false);
    case FormulaOp::kNext:
      if (t < e) Follow(n.a, t + 1, a, e, negated, w);
      return;
    case FormulaOp::kPrevious:
      if (t > a) Follow(n.a, t - 1, a, e, negated, w);
      return;
    case FormulaOp::kEventually:
    case FormulaOp::kAlways:
    case FormulaOp::kOnce:
    case FormulaOp::kHistorically:
      for (std::int64_t x = r.from; x <= r.to; ++x) {
        if (Rho(n.a, x, a, e) == value) return Follow(n.a, x, a, e, negated, w);
      }
      return;  // an empty window: a constant
    case FormulaOp::kUntil:
    case FormulaOp::kThen: {
      const bool until = n.op == FormulaOp::kUntil;
      if (!until) r = {t, e};
      for (std::int64_t t1 = r.from; t1 <= r.to; ++t1) {
        double before = until ? rho_max_ : -rho_max_;
        std::int64_t chosen = -1;  // the step of `before`, -1 while it is the empty constant
        for (std::int64_t t2 = t; t2 < t1; ++t2) {
          const double p = Rho(n.a, t2, a, t1);
          if (t2 == t || (until ? p < before : p > before)) before = p, chosen = t2;
        }
        const double q = Rho(n.b, t1, a, e);
        if (Min(q, before) != value) continue;
        if (q == value) return Follow(n.b, t1, a, e, negated, w);
        if (chosen >= 0) Follow(n.a, chosen, a, t1, negated, w);
        return;
      }
      return;
    }
    case FormulaOp::kSince:
    case FormulaOp::kSinceThen: {
      // The terms in Compute's order: t' from the latest to the earliest.
      const bool since = n.op == FormulaOp::kSince;
      if (!since) r = {a, t};
      for (std::int64_t t1 = r.to; t1 >= r.from; --t1) {
        double before = since ? rho_max_ : -rho_max_;
        std::int64_t chosen = -1;
        for (std::int64_t t2 = t; t2 > t1; --t2) {
          const double p = Rho(n.a, t2, t1, e);
          if (t2 == t || (since ? p < before : p > before)) before = p, chosen = t2;
        }
        const double q = Rho(n.b, t1, a, e);
        if (Min(q, before) != value) continue;
        if (q == value) return Follow(n.b, t1, a, e, negated, w);
        if (chosen >= 0) Follow(n.a, chosen, t1, e, negated, w);
        return;
      }
      return;
    }
  }
}

double Interpreter::Rho(NodeId id, std::int64_t t, std::int64_t a, std::int64_t e) {
  const FormulaNode& node = model_.formulas.node(id);
  // Leaves are a table read: memoizing them would only cost memory.
  if (IsLeaf(node.op)) return Compute(id, t, a, e);
  // A node without past operators never reads before its position, one without future
  // operators never after it: their window start or end does not matter.
  if (!node.past) a = t;
  if (!node.future) e = t;
  const std::uint64_t side = n_ + 1;
  const auto ut = static_cast<std::uint64_t>(t), ua = static_cast<std::uint64_t>(a),
             ue = static_cast<std::uint64_t>(e);
  if (dense_ && !(node.past && node.future)) {
    const std::uint64_t key = node.past ? ua * side + ut : ut * side + ue;
    std::vector<char>& known = dense_known_[id];
    if (known.empty()) {
      known.assign(side * side, 0);
      dense_values_[id].assign(side * side, 0.0);
    }
    if (known[key]) return dense_values_[id][key];
    double value = Compute(id, t, a, e);
    known[key] = 1;
    dense_values_[id][key] = value;
    return value;
  }
  const std::uint64_t key = (ut * side + ua) * side + ue;
  auto& memo = memo_[id];
  auto it = memo.find(key);
  if (it != memo.end()) return it->second;
  double value = Compute(id, t, a, e);
  memo.emplace(key, value);
  return value;
}

double Interpreter::Compute(NodeId id, std::int64_t t, std::int64_t a, std::int64_t e) {
  const FormulaNode& n = model_.formulas.node(id);
  Range r = OperandRange(n, t, a, e);
  switch (n.op) {
    case FormulaOp::kTrue:
      return rho_max_;
    case FormulaOp::kFalse:
      return -rho_max_;
    case FormulaOp::kAtom:
      return atoms_[n.a * n_ + static_cast<std::size_t>(t)];
    case FormulaOp::kNot:
      return -Rho(n.a, t, a, e);
    case FormulaOp::kAnd:
      return Min(Rho(n.a, t, a, e), Rho(n.b, t, a, e));
    case FormulaOp::kOr:
      return Max(Rho(n.a, t, a, e), Rho(n.b, t, a, e));
    case FormulaOp::kImplies:
      return Max(-Rho(n.a, t, a, e), Rho(n.b, t, a, e));
    case FormulaOp::kNext:
      // Strong next: false on the last step of the window.
      return t < e ? Rho(n.a, t + 1, a, e) : -rho_max_;
    case FormulaOp::kPrevious:
      // Strong previous: false on the first step of the window.
      return t > a ? Rho(n.a, t - 1, a, e) : -rho_max_;
    case FormulaOp::kEventually:
    case FormulaOp::kOnce: {
      if (r.from > r.to) return -rho_max_;  // empty max
      double v = Rho(n.a, r.from, a, e);
      for (std::int64_t x = r.from + 1; x <= r.to; ++x) v = Max(v, Rho(n.a, x, a, e));
      return v;
    }
    case FormulaOp::kAlways:
    case FormulaOp::kHistorically: {
      if (r.from > r.to) return rho_max_;  // empty min
      double v = Rho(n.a, r.from, a, e);
      for (std::int64_t x = r.from + 1; x <= r.to; ++x) v = Min(v, Rho(n.a, x, a, e));
      return v;
    }
    case FormulaOp::kUntil:
    case FormulaOp::kThen: {
      // U: max over t' of min(rho(q, t', a, e), min over t'' in [t, t') of rho(p, t'', a, t')).
      // T: the same with max over t'' (an empty min is +rho_max, an empty max -rho_max).
      bool until = n.op == FormulaOp::kUntil;
      if (!until) r = {t, e};  // T has no bounds
      if (r.from > r.to) return -rho_max_;
      double v = 0;
      for (std::int64_t t1 = r.from; t1 <= r.to; ++t1) {
        double before = until ? rho_max_ : -rho_max_;  // the empty case, t' = t
        for (std::int64_t t2 = t; t2 < t1; ++t2) {
          double p = Rho(n.a, t2, a, t1);
          before = t2 == t ? p : until ? Min(before, p) : Max(before, p);
        }
        double term = Min(Rho(n.b, t1, a, e), before);
        v = t1 == r.from ? term : Max(v, term);
      }
      return v;
    }
    case FormulaOp::kSince:
    case FormulaOp::kSinceThen: {
      // S: max over t' of min(rho(q, t', a, e), min over t'' in (t', t] of rho(p, t'', t', e)):
      // U's time mirror; the left operand is read on the window that starts at t'. The terms
      // go from the latest t' to the earliest (the mirror of U's order). T's mirror, which only
      // a formula's time mirror has (model.h), is the same with max over t''.
      const bool since = n.op == FormulaOp::kSince;
      if (!since) r = {a, t};  // no bounds
      if (r.from > r.to) return -rho_max_;
      double v = 0;
      for (std::int64_t t1 = r.to; t1 >= r.from; --t1) {
        double before = since ? rho_max_ : -rho_max_;  // the empty case, t' = t
        for (std::int64_t t2 = t; t2 > t1; --t2) {
          double p = Rho(n.a, t2, t1, e);
          before = t2 == t ? p : since ? Min(before, p) : Max(before, p);
        }
        double term = Min(Rho(n.b, t1, a, e), before);
        v = t1 == r.to ? term : Max(v, term);
      }
      return v;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace tltl
