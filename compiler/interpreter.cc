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
  } else {
    memo_.resize(nodes);
  }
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
  return Rho(formula, 0, static_cast<std::int64_t>(n_) - 1);
}

double Interpreter::Robustness(NodeId formula, std::size_t a, std::size_t e) {
  return Rho(formula, static_cast<std::int64_t>(a), static_cast<std::int64_t>(e));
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
  Follow(formula, 0, static_cast<std::int64_t>(n_) - 1, false, w);
  return w;
}

// The same choices as Compute, replayed: at each min/max the operand whose value the result
// took (the first of equal ones), until an atom or a constant.
void Interpreter::Follow(NodeId id, std::int64_t a, std::int64_t e, bool negated, Witness& w) {
  const FormulaNode& n = model_.formulas.node(id);
  w.path.push_back(id);
  const double value = Rho(id, a, e);
  auto pick = [&](NodeId x, std::int64_t xa, std::int64_t xe, bool neg, NodeId y, std::int64_t ya,
                  std::int64_t ye, bool yneg) {
    const double vx = neg ? -Rho(x, xa, xe) : Rho(x, xa, xe);
    if (vx == value) return Follow(x, xa, xe, negated != neg, w);
    Follow(y, ya, ye, negated != yneg, w);
  };
  std::int64_t from = n.bounded ? a + n.lo : a;
  std::int64_t to = n.bounded ? std::min(a + n.hi, e) : e;
  switch (n.op) {
    case FormulaOp::kTrue:
    case FormulaOp::kFalse:
      return;
    case FormulaOp::kAtom:
      w.found = true;
      w.atom = n.a;
      w.step = static_cast<std::size_t>(a);
      w.negated = negated;
      return;
    case FormulaOp::kNot:
      return Follow(n.a, a, e, !negated, w);
    case FormulaOp::kAnd:
    case FormulaOp::kOr:
      return pick(n.a, a, e, false, n.b, a, e, false);
    case FormulaOp::kImplies:
      return pick(n.a, a, e, true, n.b, a, e, false);
    case FormulaOp::kNext:
      if (a < e) Follow(n.a, a + 1, e, negated, w);
      return;
    case FormulaOp::kEventually:
    case FormulaOp::kAlways:
      for (std::int64_t t = from; t <= to; ++t) {
        if (Rho(n.a, t, e) == value) return Follow(n.a, t, e, negated, w);
      }
      return;  // an empty window: a constant
    case FormulaOp::kUntil:
    case FormulaOp::kThen: {
      const bool until = n.op == FormulaOp::kUntil;
      if (!until) from = a, to = e;
      for (std::int64_t t1 = from; t1 <= to; ++t1) {
        double before = until ? rho_max_ : -rho_max_;
        std::int64_t chosen = -1;  // the step of `before`, -1 while it is the empty constant
        for (std::int64_t t2 = a; t2 < t1; ++t2) {
          const double p = Rho(n.a, t2, t1);
          if (t2 == a || (until ? p < before : p > before)) before = p, chosen = t2;
        }
        const double q = Rho(n.b, t1, e);
        if (Min(q, before) != value) continue;
        if (q == value) return Follow(n.b, t1, e, negated, w);
        if (chosen >= 0) Follow(n.a, chosen, t1, negated, w);
        return;
      }
      return;
    }
  }
}

double Interpreter::Rho(NodeId id, std::int64_t a, std::int64_t e) {
  // Leaves are a table read: memoizing them would only cost memory.
  if (IsLeaf(model_.formulas.node(id).op)) return Compute(id, a, e);
  std::uint64_t key = static_cast<std::uint64_t>(a) * (n_ + 1) + static_cast<std::uint64_t>(e);
  if (dense_) {
    std::vector<char>& known = dense_known_[id];
    if (known.empty()) {
      known.assign((n_ + 1) * (n_ + 1), 0);
      dense_values_[id].assign((n_ + 1) * (n_ + 1), 0.0);
    }
    if (known[key]) return dense_values_[id][key];
    double value = Compute(id, a, e);
    known[key] = 1;
    dense_values_[id][key] = value;
    return value;
  }
  auto& memo = memo_[id];
  auto it = memo.find(key);
  if (it != memo.end()) return it->second;
  double value = Compute(id, a, e);
  memo.emplace(key, value);
  return value;
}

double Interpreter::Compute(NodeId id, std::int64_t a, std::int64_t e) {
  const FormulaNode& n = model_.formulas.node(id);
  // The time range of F, G and U: [a, e], or [a + lo, min(a + hi, e)] when bounded.
  std::int64_t from = n.bounded ? a + n.lo : a;
  std::int64_t to = n.bounded ? std::min(a + n.hi, e) : e;
  switch (n.op) {
    case FormulaOp::kTrue:
      return rho_max_;
    case FormulaOp::kFalse:
      return -rho_max_;
    case FormulaOp::kAtom:
      return atoms_[n.a * n_ + static_cast<std::size_t>(a)];
    case FormulaOp::kNot:
      return -Rho(n.a, a, e);
    case FormulaOp::kAnd:
      return Min(Rho(n.a, a, e), Rho(n.b, a, e));
    case FormulaOp::kOr:
      return Max(Rho(n.a, a, e), Rho(n.b, a, e));
    case FormulaOp::kImplies:
      return Max(-Rho(n.a, a, e), Rho(n.b, a, e));
    case FormulaOp::kNext:
      // Strong next: false on the last step of the window.
      return a < e ? Rho(n.a, a + 1, e) : -rho_max_;
    case FormulaOp::kEventually: {
      if (from > to) return -rho_max_;  // empty max
      double r = Rho(n.a, from, e);
      for (std::int64_t t = from + 1; t <= to; ++t) r = Max(r, Rho(n.a, t, e));
      return r;
    }
    case FormulaOp::kAlways: {
      if (from > to) return rho_max_;  // empty min
      double r = Rho(n.a, from, e);
      for (std::int64_t t = from + 1; t <= to; ++t) r = Min(r, Rho(n.a, t, e));
      return r;
    }
    case FormulaOp::kUntil:
    case FormulaOp::kThen: {
      // U: max over t' of min(rho(q, t', e), min over t'' in [a, t') of rho(p, t'', t')).
      // T: the same with max over t'' (an empty min is +rho_max, an empty max -rho_max).
      bool until = n.op == FormulaOp::kUntil;
      if (!until) from = a, to = e;  // T has no bounds
      if (from > to) return -rho_max_;
      double r = 0;
      for (std::int64_t t1 = from; t1 <= to; ++t1) {
        double before = until ? rho_max_ : -rho_max_;  // the empty case, t' = a
        for (std::int64_t t2 = a; t2 < t1; ++t2) {
          double p = Rho(n.a, t2, t1);
          before = t2 == a ? p : until ? Min(before, p) : Max(before, p);
        }
        double term = Min(Rho(n.b, t1, e), before);
        r = t1 == from ? term : Max(r, term);
      }
      return r;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace tltl
