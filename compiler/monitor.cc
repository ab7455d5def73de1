// The online monitor's planner (monitor.h). With e the window end (the last row pushed) and
// psi(a, e) a node's robustness on [a, e], every node is asked for
//   At(k)   psi(k, e) for a fixed position k,
//   Agg(k)  max (or min) over a in [k, e] of psi(a, e)  (the identity -inf / +inf while e < k),
//   Last    psi(e, e),
// and a conjunction under a max (a disjunction under a min) for
//   Conj(S, k)  max over a in [k, e] of min(S_a, psi(a, e)),
// S a value known at position a once row a has arrived (a state formula, its running max, or
// its value one row earlier). The updates (docs/codegen.md, "The online monitor"):
//   F psi:  At(k) = Agg_max psi (k);  Agg_max(k) = Agg_max psi (k);  Agg_min(k) = Last psi
//   X psi:  At(k) = e > k ? At psi (k+1) : -rho;  Agg(k) = op(Agg psi (k+1), -rho);  Last = -rho
//   p U q (state operands):  M = max(M, min(q_e, min of p over [k, e)))
//   Conj(S, F psi, k) = Conj(running max of S from k, psi, k)
//   Conj(S, G q, k) = min(max(previous, S_e), q_e)             (q a state formula)
//   Conj(S, X psi, k) = max(Conj(S one row late, psi, k+1), min(S_e, -rho))
// and the duals (min for max, G for F). A state formula (no temporal operator) at a fixed
// position is captured when its row arrives; over [k, e] it is a running max or min.
// Values drop operands by absorption (F G p is p_e), so NaN is tracked apart: the steps each
// atom is read at on [0, e] are a few ranges, and a NaN there makes the value NaN, as in the
// whole-trajectory kernel; so the registers use the plain min/max, constants are folded and
// what nothing reads is dropped (Prune).
#include "monitor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <tuple>

#include <fmt/format.h>

#include "kernel_plan.h"
#include "names.h"

namespace tltl {

namespace {

constexpr const char* kRho = "detail::rho_max";
constexpr const char* kNegRho = "-detail::rho_max";
constexpr const char* kInf = "detail::inf";
constexpr const char* kNegInf = "-detail::inf";
constexpr std::int64_t kEndless = std::numeric_limits<std::int64_t>::max();

std::string Neg(const std::string& a) { return a[0] == '-' ? a.substr(1) : "-" + a; }

// A read of the value `var` (an atom `pJ`, or a past formula's value at its row) at the steps
// s in [lo, hi] (hi kEndless: up to e), each once row s + delay has arrived and not before
// row `start`.
struct Read {
  NodeId atom;      // the atom's index (the order of the checks), kNoAtom for a past formula
  std::string var;  // the value read
  std::int64_t lo, hi, delay, start;
  static constexpr NodeId kNoAtom = ~NodeId{0};
  bool operator<(const Read& o) const {
    return std::tie(atom, var, lo, hi, delay, start) <
           std::tie(o.atom, o.var, o.lo, o.hi, o.delay, o.start);
  }
};

class Builder {
 public:
  explicit Builder(const Model& model) : model_(model), rho_inf_(std::isinf(model.rho_max)) {}

  MonitorPlan Build(NodeId root) {
    kernel_ = PlanKernel(model_, root);
    if (!kernel_.past_unsupported.empty()) Fail(kernel_.past_unsupported);
    plan_.value = ok_ ? At(root, 0) : "0.0";
    ReadsAt(root, 0);
    if (!ok_) {
      MonitorPlan none;
      none.why_not = plan_.why_not;
      return none;
    }
    Nan();
    Prune();
    plan_.constant = true;
    return plan_;
  }

 private:
  const FormulaNode& Node(NodeId id) const { return model_.formulas.node(id); }
  // A state formula: its value at a position is known once that row has arrived. Past
  // formulas (KernelPlan::stepped) are, on the window [0, e]: their recurrences run forward.
  bool State(NodeId id) const { return !Node(id).temporal || kernel_.stepped[id]; }

  std::string Fail(const std::string& why) {
    if (ok_) plan_.why_not = why;
    ok_ = false;
    return "0.0";
  }
  // The place of a constant operand in -inf <= -rho < +rho <= +inf (1..4), 0 for a variable.
  int Rank(const std::string& a) const {
    if (a == kNegInf) return 1;
    if (a == kNegRho) return rho_inf_ ? 1 : 2;
    if (a == kRho) return rho_inf_ ? 4 : 3;
    if (a == kInf) return 4;
    return 0;
  }
  // max (or min) of a and b, folded when an operand is a constant. The plain min and max
  // suffice (detail::min_fast): an operand is NaN only when the NaN flag makes the value NaN.
  std::string Op(bool max, const std::string& a, const std::string& b) const {
    const int ra = Rank(a), rb = Rank(b);
    if (ra != 0 && rb != 0) return (max ? ra >= rb : ra <= rb) ? a : b;
    const int identity = max ? 1 : 4, absorbing = max ? 4 : 1;
    if (ra == identity) return b;
    if (rb == identity) return a;
    if (ra == absorbing) return a;
    if (rb == absorbing) return b;
    return fmt::format("detail::{}_fast({}, {})", max ? "max" : "min", a, b);
  }
  std::string Fresh() { return LocalName(Role::kMonitor, next_++); }
  std::string Member(const std::string& init) {
    std::string name = Fresh();
    plan_.members.push_back({name, init});
    return name;
  }
  std::string Local(const std::string& expr) {
    if (Rank(expr) != 0) return expr;  // a constant stays one, for Op to fold
    std::string name = Fresh();
    plan_.body.push_back(fmt::format("const double {} = {};", name, expr));
    return name;
  }
  // `e >= k`, or "" when always true.
  std::string Ge(std::int64_t k) {
    if (k <= 0) return "";
    plan_.uses_step = true;
    return fmt::format("e >= {}u", k);
  }
  std::string Sel(const std::string& cond, const std::string& a, const std::string& b) {
    return cond.empty() ? a : Local(fmt::format("{} ? {} : {}", cond, a, b));
  }
  // `reg = next;`, only on the rows where `cond` holds ("": every row).
  void Update(const std::string& reg, const std::string& cond, const std::string& next) {
    if (next == reg) return;  // folded away: the register keeps its value
    plan_.body.push_back(cond.empty() ? fmt::format("{} = {};", reg, next)
                                      : fmt::format("{0} = {1} ? {2} : {0};", reg, cond, next));
  }
  // A register that takes op(register, x) at every row from row k on.
  std::string Running(bool max, std::int64_t k, const std::string& x) {
    const std::string r = Member(max ? kNegInf : kInf);
    Update(r, Ge(k), Op(max, r, x));
    return r;
  }

  // ---- the four quantities ---------------------------------------------------------------

  // The value of a constant, an atom or a connective (`!`, `&&`, `||`, `->`) over its
  // operands' values `value(child)`, with the plain min/max (Op) or, for past formulas, the
  // propagating ones (Prop); "" for any other node.
  template <typename Value>
  std::string Connective(const FormulaNode& n, bool propagate, Value&& value) {
    auto op = [&](bool max, const std::string& a, const std::string& b) {
      return propagate ? Prop(max, a, b) : Op(max, a, b);
    };
    switch (n.op) {
      case FormulaOp::kTrue:
        return kRho;
      case FormulaOp::kFalse:
        return kNegRho;
      case FormulaOp::kAtom:
        return LocalName(Role::kAtom, n.a);
      case FormulaOp::kNot:
        return Local(Neg(value(n.a)));
      case FormulaOp::kAnd:
      case FormulaOp::kOr: {
        // Each operand may add locals: the left one first, in its own statement (the order
        // of evaluation of a call's arguments is the compiler's choice).
        const std::string a = value(n.a);
        return Local(op(n.op == FormulaOp::kOr, a, value(n.b)));
      }
      case FormulaOp::kImplies: {
        const std::string a = value(n.a);
        return Local(op(true, Neg(a), value(n.b)));
      }
      default:
        return "";
    }
  }

  // A state formula's value at the current row.
  std::string Cur(NodeId id) {
    auto it = cur_.find(id);
    if (it != cur_.end()) return it->second;
    if (kernel_.stepped[id]) return cur_[id] = Past(id);
    const FormulaNode& n = Node(id);
    std::string v = Connective(n, false, [&](NodeId c) { return Cur(c); });
    if (v.empty()) v = Fail("a temporal operator inside a state formula");
    return cur_[id] = v;
  }

  // ---- past formulas ----------------------------------------------------------------------

  // The NaN-propagating min/max (detail::min/max) of a past formula's recurrences, folding
  // only identities: a past formula's value must be NaN when it read a NaN (see AddReads),
  // which absorption (max(x, +inf) = +inf) would lose.
  std::string Prop(bool max, const std::string& a, const std::string& b) const {
    const int identity = max ? 1 : 4;
    if (Rank(a) == identity) return b;
    if (Rank(b) == identity) return a;
    return fmt::format("detail::{}({}, {})", max ? "max" : "min", a, b);
  }

  // A register holding `value` from k rows ago (0: `value` itself; 0.0 before row k, which
  // the callers never read). The delay line shifts after the row, oldest first: each line
  // goes before those of the younger registers.
  std::string RowsAgo(const std::string& value, std::int64_t k,
                      std::map<std::int64_t, std::string>& line) {
    if (k == 0) return value;
    auto it = line.find(k);
    if (it != line.end()) return it->second;
    const std::string younger = RowsAgo(value, k - 1, line);
    const std::string r = Member("0.0");
    plan_.post.insert(plan_.post.begin(), fmt::format("{} = {};", r, younger));
    return line[k] = r;
  }

  // The value at the current row e of past formula `id` (KernelPlan::stepped) on [0, e], by
  // its forward recurrence (the mirror of the sweep's, docs/codegen.md "Past-time
  // operators"), with every min/max NaN-propagating, its state formulas included.
  std::string Past(NodeId id) {
    auto it = past_.find(id);
    if (it != past_.end()) return it->second;
    const FormulaNode& n = Node(id);
    std::string v;
    auto bounded_window = [&](bool max, NodeId operand) {
      // O[l,h] / H[l,h]: rows [max(e - h, 0), e - l]; empty while e < l.
      if (n.hi > kMaxMonitorWindow) {
        return Fail(fmt::format("a bounded past window longer than {} steps", kMaxMonitorWindow));
      }
      std::map<std::int64_t, std::string> line;
      const std::string p = Past(operand);
      std::string r = max ? kNegInf : kInf;
      for (std::int64_t j = n.lo; j <= n.hi; ++j) {
        r = Local(Prop(max, r, Sel(Ge(j), RowsAgo(p, j, line), max ? kNegInf : kInf)));
      }
      return Sel(Ge(n.lo), r, max ? kNegRho : kRho);
    };
    v = Connective(n, true, [&](NodeId c) { return Past(c); });
    if (!v.empty()) return past_[id] = v;
    switch (n.op) {
      case FormulaOp::kPrevious: {
        // The operand one row ago; -rho_max at row 0 (the register's first value).
        const std::string r = Member(kNegRho);
        v = Local(r);
        plan_.post.push_back(fmt::format("{} = {};", r, Past(n.a)));
        break;
      }
      case FormulaOp::kOnce:
      case FormulaOp::kHistorically: {
        const bool max = n.op == FormulaOp::kOnce;
        if (n.bounded) {
          v = bounded_window(max, n.a);
          break;
        }
        const std::string r = Member(max ? kNegInf : kInf);
        Update(r, "", Prop(max, r, Past(n.a)));
        v = r;
        break;
      }
      case FormulaOp::kSince: {
        const std::string p = Past(n.a), q = Past(n.b);
        if (!n.bounded) {
          // w: the best term with t' < e so far, extended by p_e; the term t' = e is
          // min(q_e, rho_max). At row 0 there is no t' < e (p is not read).
          const std::string w = Member(kNegInf);
          plan_.uses_step = true;
          const std::string later =
              Local(fmt::format("e == 0u ? {} : {}", kNegInf, Prop(false, p, w)));
          Update(w, "", Prop(true, q, later));
          v = Local(Prop(true, Prop(false, q, kRho), later));
          break;
        }
        if (n.hi > kMaxMonitorWindow) {
          v = Fail(fmt::format("a bounded past window longer than {} steps", kMaxMonitorWindow));
          break;
        }
        // max over j in [l, min(h, e)] of min(q_{e-j}, p_e .. p_{e-j+1}).
        std::map<std::int64_t, std::string> pl, ql;
        std::string run = kRho, r = kNegInf;
        for (std::int64_t j = 0; j <= n.hi; ++j) {
          if (j >= n.lo) {
            const std::string term = Prop(false, RowsAgo(q, j, ql), run);
            r = Local(Prop(true, r, Sel(Ge(j), Local(term), kNegInf)));
          }
          if (j < n.hi) run = Local(Prop(false, run, RowsAgo(p, j, pl)));
        }
        v = Sel(Ge(n.lo), r, kNegRho);
        break;
      }
      default:
        v = Fail("a future-time operator under a past-time one");
        break;
    }
    return past_[id] = v;
  }

  std::string At(NodeId id, std::int64_t k) {
    const auto key = std::make_pair(id, k);
    auto it = at_.find(key);
    if (it != at_.end()) return it->second;
    return at_[key] = ComputeAt(id, k);
  }

  std::string ComputeAt(NodeId id, std::int64_t k) {
    const FormulaNode& n = Node(id);
    if (State(id)) {
      // Captured when row k arrives.
      const std::string r = Member("0.0");
      const std::string v = Cur(id);
      plan_.uses_step = true;
      Update(r, fmt::format("e == {}u", k), v);
      return r;
    }
    switch (n.op) {
      case FormulaOp::kNot:
        return Local(Neg(At(n.a, k)));
      case FormulaOp::kAnd:
      case FormulaOp::kOr: {
        const std::string a = At(n.a, k);  // before the right operand's locals (see Connective)
        return Local(Op(n.op == FormulaOp::kOr, a, At(n.b, k)));
      }
      case FormulaOp::kImplies: {
        const std::string a = At(n.a, k);
        return Local(Op(true, Neg(a), At(n.b, k)));
      }
      case FormulaOp::kNext:
        return Sel(Ge(k + 1), At(n.a, k + 1), kNegRho);
      case FormulaOp::kEventually:
      case FormulaOp::kAlways: {
        const bool ev = n.op == FormulaOp::kEventually;
        if (!n.bounded) return Agg(n.a, k, ev);
        const std::string empty = ev ? kNegRho : kRho;
        if (State(n.a)) {
          // The window [k+lo, k+hi] of a state formula: a running reduction over it.
          const std::string r = Member(ev ? kNegInf : kInf);
          const std::string v = Cur(n.a);
          std::string cond = Ge(k + n.lo);
          plan_.uses_step = true;
          cond += fmt::format("{}e <= {}u", cond.empty() ? "" : " && ", k + n.hi);
          Update(r, cond, Op(ev, r, v));
          return Sel(Ge(k + n.lo), r, empty);
        }
        if (n.hi - n.lo + 1 > kMaxMonitorWindow) {
          return Fail(fmt::format("a bounded window wider than {} steps over a temporal operand",
                                  kMaxMonitorWindow));
        }
        std::string r = ev ? kNegInf : kInf;
        for (std::int64_t j = n.lo; j <= n.hi; ++j) {
          r = Local(Op(ev, r, Sel(Ge(k + j), At(n.a, k + j), ev ? kNegInf : kInf)));
        }
        return Sel(Ge(k + n.lo), r, empty);
      }
      case FormulaOp::kUntil:
      case FormulaOp::kThen: {
        const bool until = n.op == FormulaOp::kUntil;
        if (!State(n.a)) return Fail("`U` or `T` with a temporal left operand");
        if (!State(n.b)) {
          // max over t' in [k, e] of min(S_t', q(t', e)) with S_t' the min (U) / max (T) of p
          // over [k, t'): a conjunction under a max, S one row late.
          if (n.bounded) return Fail("a bounded `U[l,h]` with a temporal right operand");
          const std::string run = Running(!until, k, Cur(n.a));
          const std::string late = Delay(run);
          plan_.uses_step = true;
          const std::string before =
              Local(fmt::format("e == {}u ? {} : {}", k, until ? kRho : kNegRho, late));
          return ConjWith(before, {n.b, false}, k, true);
        }
        const std::int64_t lo = n.bounded ? n.lo : 0;
        const std::int64_t hi = n.bounded ? k + n.hi : kEndless;
        // before: the min (U) / max (T) of p over [k, e), the empty one +-rho_max.
        const std::string run = Member(until ? kInf : kNegInf);
        plan_.uses_step = true;
        const std::string before =
            Local(fmt::format("e == {}u ? {} : {}", k, until ? kRho : kNegRho, run));
        const std::string best = Member(kNegInf);
        const std::string term = Local(Op(false, Cur(n.b), before));
        std::string cond = Ge(k + lo);
        if (hi != kEndless) {
          plan_.uses_step = true;
          cond += (cond.empty() ? "" : " && ") + fmt::format("e <= {}u", hi);
        }
        Update(best, cond, Op(true, best, term));
        const std::string from_k = Ge(k);
        Update(run, from_k, Op(!until, run, Cur(n.a)));
        return Sel(Ge(k + lo), best, kNegRho);
      }
      default:
        return Fail("an operator the monitor does not know");
    }
  }

  // max (sup) / min over a in [k, e] of psi(a, e); the identity while e < k.
  std::string Agg(NodeId id, std::int64_t k, bool sup) {
    const auto key = std::make_tuple(id, k, sup);
    auto it = agg_.find(key);
    if (it != agg_.end()) return it->second;
    return agg_[key] = ComputeAgg(id, k, sup);
  }

  std::string ComputeAgg(NodeId id, std::int64_t k, bool sup) {
    const FormulaNode& n = Node(id);
    const std::string identity = sup ? kNegInf : kInf;
    if (State(id)) return Running(sup, k, Cur(id));
    auto guarded = [&](const std::string& v) { return Sel(Ge(k), v, identity); };
    switch (n.op) {
      case FormulaOp::kNot:
        return Local(Neg(Agg(n.a, k, !sup)));
      case FormulaOp::kOr:
      case FormulaOp::kAnd:
      case FormulaOp::kImplies: {
        // The max of `||` and `->` and the min of `&&` split over the operands; the other
        // reductions are Conj's.
        const bool implies = n.op == FormulaOp::kImplies;
        if (sup != (n.op != FormulaOp::kAnd)) return Conj(id, k, sup);
        const std::string a = Agg(n.a, k, implies ? !sup : sup);  // first (see Connective)
        const std::string b = Agg(n.b, k, sup);
        return Local(Op(sup, implies ? Neg(a) : a, b));
      }
      case FormulaOp::kNext:
        return guarded(Local(Op(sup, Agg(n.a, k + 1, sup), kNegRho)));
      case FormulaOp::kEventually:
      case FormulaOp::kAlways: {
        const bool ev = n.op == FormulaOp::kEventually;
        if (!n.bounded) {
          // Same kind (max of F): the union of the windows. Other kind: the max over a of
          // suffix minima is the last one's.
          return ev == sup ? Agg(n.a, k, sup) : guarded(Last(n.a));
        }
        const std::string empty = ev ? kNegRho : kRho;
        if (ev == sup) {
          // The windows [a+lo, a+hi] for a in [k, e] cover [k+lo, e]; with lo > 0 the last
          // ones are empty.
          const std::string inner = Agg(n.a, k + n.lo, sup);
          return guarded(n.lo > 0 ? Local(Op(sup, inner, empty)) : inner);
        }
        if (n.lo == n.hi) {  // one step: X^lo
          const std::string inner = Agg(n.a, k + n.lo, sup);
          return guarded(n.lo > 0 ? Local(Op(sup, inner, empty)) : inner);
        }
        if (rho_inf_ && n.lo > 0) return guarded(empty);  // the empty window's -inf / +inf
        return Fail("the min of a sliding F window (or the max of a G window) over time");
      }
      case FormulaOp::kUntil:
      case FormulaOp::kThen: {
        if (!State(n.a) || !State(n.b)) return Fail("`U` or `T` with a temporal operand");
        if (!rho_inf_) return Fail("`U` or `T` under F or G with a finite rho_max");
        const bool until = n.op == FormulaOp::kUntil;
        if (until && sup && (!n.bounded || n.lo == 0)) return Agg(n.b, k, true);
        if (!until && sup) return At(id, k);          // the window from k dominates
        if (!until && !sup) return guarded(kNegInf);  // T(e, e) = min(q_e, -inf)
        return Fail("`U` under G (or a bounded `U[l,h]` with l > 0 under F)");
      }
      default:
        return Fail("an operator the monitor does not know");
    }
  }

  std::string Last(NodeId id) {
    auto it = last_.find(id);
    if (it != last_.end()) return it->second;
    return last_[id] = ComputeLast(id);
  }

  std::string ComputeLast(NodeId id) {
    const FormulaNode& n = Node(id);
    if (State(id)) return Cur(id);
    switch (n.op) {
      case FormulaOp::kNot:
        return Local(Neg(Last(n.a)));
      case FormulaOp::kAnd:
      case FormulaOp::kOr:
        return Local(Op(n.op == FormulaOp::kOr, Last(n.a), Last(n.b)));
      case FormulaOp::kImplies:
        return Local(Op(true, Neg(Last(n.a)), Last(n.b)));
      case FormulaOp::kNext:
        return kNegRho;
      case FormulaOp::kEventually:
      case FormulaOp::kAlways:
        if (n.bounded && n.lo > 0) return n.op == FormulaOp::kEventually ? kNegRho : kRho;
        return Last(n.a);
      case FormulaOp::kUntil:
        if (n.bounded && n.lo > 0) return kNegRho;
        return Local(Op(false, Last(n.b), kRho));
      case FormulaOp::kThen:
        return Local(Op(false, Last(n.b), kNegRho));
      default:
        return Fail("an operator the monitor does not know");
    }
  }

  // ---- conjunctions under a max (disjunctions under a min) --------------------------------

  // One operand of a junction, possibly negated.
  struct Operand {
    NodeId id;
    bool neg;
  };

  // The operands of a conjunction (`conj`) or a disjunction, through negations and `->`:
  // !(a && b) is !a || !b, a -> b is !a || b.
  void Flatten(NodeId id, bool neg, bool conj, std::vector<Operand>& out) {
    const FormulaNode& n = Node(id);
    if (n.op == FormulaOp::kNot) return Flatten(n.a, !neg, conj, out);
    bool is_conj = false;
    Operand x{n.a, neg}, y{n.b, neg};
    switch (n.op) {
      case FormulaOp::kAnd:
        is_conj = !neg;
        break;
      case FormulaOp::kOr:
        is_conj = neg;
        break;
      case FormulaOp::kImplies:
        is_conj = neg;
        x.neg = !neg;
        break;
      default:
        out.push_back({id, neg});
        return;
    }
    if (is_conj != conj) {
      out.push_back({id, neg});
      return;
    }
    Flatten(x.id, x.neg, conj, out);
    Flatten(y.id, y.neg, conj, out);
  }

  // True for F G psi and G F psi: their value at every position a <= e is psi(e, e).
  bool PositionFree(NodeId id) const {
    const FormulaNode& n = Node(id);
    if (n.bounded || (n.op != FormulaOp::kEventually && n.op != FormulaOp::kAlways)) return false;
    const FormulaNode& c = Node(n.a);
    return !c.bounded && c.op != n.op &&
           (c.op == FormulaOp::kEventually || c.op == FormulaOp::kAlways);
  }

  std::string Signed(const std::string& v, bool neg) { return neg ? Local(Neg(v)) : v; }

  // max (sup) over a in [k, e] of the conjunction `id` at a (min of a disjunction for !sup).
  std::string Conj(NodeId id, std::int64_t k, bool sup) {
    std::vector<Operand> ops;
    Flatten(id, false, sup, ops);
    return ConjOps("", ops, k, sup);
  }

  // max (sup) over a in [k, e] of min(S_a, the operands at a); S "" when there is none.
  std::string ConjOps(std::string s, const std::vector<Operand>& ops, std::int64_t k, bool sup) {
    std::string free;  // the position-free operands' junction
    std::vector<Operand> temporal;
    auto join = [&](std::string& acc, const std::string& v) {
      acc = acc.empty() ? v : Local(Op(!sup, acc, v));
    };
    for (const Operand& o : ops) {
      if (State(o.id)) {
        join(s, Signed(Cur(o.id), o.neg));
      } else if (PositionFree(o.id)) {
        join(free, Signed(Last(Node(o.id).a), o.neg));
      } else {
        temporal.push_back(o);
      }
    }
    if (temporal.size() > 1) return XGroup(s, free, temporal, k, sup);
    std::string r;
    if (!temporal.empty()) {
      const Operand t = temporal[0];
      r = !s.empty() ? ConjWith(s, t, k, sup) : Signed(Agg(t.id, k, t.neg ? !sup : sup), t.neg);
    } else if (!s.empty()) {
      r = Running(sup, k, s);
    } else {
      return Sel(Ge(k), free, sup ? kNegInf : kInf);
    }
    return free.empty() ? r : Local(Op(!sup, r, free));
  }

  // Several temporal operands of one junction, all `X psi` or `!X psi`: X distributes, so
  // they are X of the junction of their operands, one row later; at a = e a strong X is
  // -rho and a negated one +rho.
  std::string XGroup(std::string s, const std::string& free, const std::vector<Operand>& temporal,
                     std::int64_t k, bool sup) {
    std::vector<Operand> inner;
    std::string end;
    for (const Operand& o : temporal) {
      if (Node(o.id).op != FormulaOp::kNext) {
        return Fail(sup ? "a conjunction of two temporal operands under F"
                        : "a disjunction of two temporal operands under G");
      }
      inner.push_back({Node(o.id).a, o.neg});
      const std::string v = o.neg ? kRho : kNegRho;
      end = end.empty() ? v : Local(Op(!sup, end, v));
    }
    if (s.empty()) s = sup ? kInf : kNegInf;  // the junction's identity
    const std::string late = Delay(s);
    const std::string rest = ConjOps(late, inner, k + 1, sup);
    const std::string last = Local(Op(!sup, s, end));
    std::string r = Sel(Ge(k), Local(Op(sup, rest, last)), sup ? kNegInf : kInf);
    return free.empty() ? r : Local(Op(!sup, r, free));
  }

  // max (sup) over a in [k, e] of min(S_a, operand(a, e)); the duals for !sup.
  std::string ConjWith(const std::string& s, Operand t, std::int64_t k, bool sup) {
    if (t.neg && Node(t.id).op != FormulaOp::kNot && !IsJunction(t.id)) {
      // max_a min(S, -psi) = -(min_a max(-S, psi)).
      return Local(Neg(ConjWith(Local(Neg(s)), {t.id, false}, k, !sup)));
    }
    const FormulaNode& n = Node(t.id);
    const std::string identity = sup ? kNegInf : kInf;
    if (State(t.id)) return Running(sup, k, Local(Op(!sup, s, Signed(Cur(t.id), t.neg))));
    if (n.op == FormulaOp::kNot) return ConjWith(s, {n.a, !t.neg}, k, sup);
    if (IsJunction(t.id)) {
      std::vector<Operand> same;
      Flatten(t.id, t.neg, sup, same);
      if (same.size() > 1) return ConjOps(s, same, k, sup);
      // The other kind distributes: max_a min(S, b || c) = max(max_a min(S, b), ...).
      std::vector<Operand> parts;
      Flatten(t.id, t.neg, !sup, parts);
      std::string r;
      for (const Operand& p : parts) {
        const std::string v = ConjWith(s, p, k, sup);
        r = r.empty() ? v : Local(Op(sup, r, v));
      }
      return r;
    }
    switch (n.op) {
      case FormulaOp::kNext: {
        // a in [k, e-1]: S_a with psi at a+1 (S one row late, from k+1); a = e: X is -rho.
        const std::string late = Delay(s);
        const std::string inner = ConjWith(late, {n.a, false}, k + 1, sup);
        const std::string last = Local(Op(!sup, s, kNegRho));
        return Sel(Ge(k), Local(Op(sup, inner, last)), identity);
      }
      case FormulaOp::kEventually:
      case FormulaOp::kAlways: {
        if (n.bounded) return Fail("a bounded F or G inside a conjunction under F or G");
        const bool same = (n.op == FormulaOp::kEventually) == sup;
        if (same) return ConjWith(Running(sup, k, s), {n.a, false}, k, sup);
        if (!State(n.a)) return Fail("G over a temporal operand inside a conjunction under F");
        // M(e) = min(max(M(e-1), S_e), q_e) (sup); the dual for !sup.
        const std::string m = Member(identity);
        const std::string cond = Ge(k);
        Update(m, cond, Op(!sup, Op(sup, m, s), Cur(n.a)));
        return m;
      }
      case FormulaOp::kUntil:
      case FormulaOp::kThen: {
        if (!sup || n.bounded || !State(n.a) || !State(n.b)) {
          return Fail(
              "`U` or `T` inside a disjunction under G, bounded, or over temporal operands");
        }
        // Pairs a <= t' <= e: min(S_a, q_t', min (U) / max (T) of p over [a, t')). The pairs
        // with a < t' (a non-empty reduction) extend by row t' - 1's p:
        //   U: G(t') = min(max(G(t'-1), S_{t'-1}), p_{t'-1})
        //   T: G(t') = max(G(t'-1), min(max of S over [k, t'), p_{t'-1}))
        // and a = t' adds min(S_t', +rho) (U) / min(S_t', -rho) (T), the empty reduction. The
        // value is the running max over t' of min(that, q_t').
        const bool until = n.op == FormulaOp::kUntil;
        const std::string p_late = Delay(Cur(n.a));
        const std::string g = Member(kNegInf);
        const std::string after = Ge(k + 1);
        const std::string next = until ? Op(false, Op(true, g, Delay(s)), p_late)
                                       : Op(true, g, Op(false, Delay(Running(true, k, s)), p_late));
        Update(g, after, next);
        const std::string w = Local(Op(true, g, Op(false, s, until ? kRho : kNegRho)));
        return Running(true, k, Local(Op(false, w, Cur(n.b))));
      }
      default:
        return Fail("an operator the monitor does not know");
    }
  }

  bool IsJunction(NodeId id) const {
    const FormulaOp op = Node(id).op;
    return op == FormulaOp::kAnd || op == FormulaOp::kOr || op == FormulaOp::kImplies;
  }

  // S one row late: its value at the previous push.
  std::string Delay(const std::string& s) {
    const std::string r = Member("0.0");
    const std::string now = Local(r);
    plan_.post.push_back(fmt::format("{} = {};", r, s));
    return now;
  }

  // ---- where NaN can enter --------------------------------------------------------------

  void AddReads(NodeId id, std::int64_t lo, std::int64_t hi, std::int64_t delay,
                std::int64_t start) {
    if (kernel_.stepped[id]) {
      // A past formula's value at its row is NaN exactly when a value it read is (its
      // recurrences propagate NaN, see Past): one read of that value.
      reads_.insert({Read::kNoAtom, Cur(id), lo, hi, delay, start});
      return;
    }
    for (NodeId atom : model_.AtomsOf(id)) {
      reads_.insert({atom, LocalName(Role::kAtom, atom), lo, hi, delay, start});
    }
  }

  // The atoms node `id` reads at position k (ReadsFrom: at every position in [k, e]).
  void ReadsAt(NodeId id, std::int64_t k) { Reads(id, k, false); }

  void Reads(NodeId id, std::int64_t k, bool ray) {
    const FormulaNode& n = Node(id);
    const std::int64_t to = ray ? kEndless : k;
    if (State(id)) return AddReads(id, k, to, 0, 0);
    switch (n.op) {
      case FormulaOp::kNot:
        return Reads(n.a, k, ray);
      case FormulaOp::kAnd:
      case FormulaOp::kOr:
      case FormulaOp::kImplies:
        Reads(n.a, k, ray);
        return Reads(n.b, k, ray);
      case FormulaOp::kNext:
        return Reads(n.a, k + 1, ray);
      case FormulaOp::kEventually:
      case FormulaOp::kAlways:
        if (!n.bounded || ray) return Reads(n.a, k + (n.bounded ? n.lo : 0), true);
        if (State(n.a)) return AddReads(n.a, k + n.lo, k + n.hi, 0, 0);
        for (std::int64_t j = n.lo; j <= n.hi && j - n.lo < kMaxMonitorWindow; ++j) {
          Reads(n.a, k + j, false);
        }
        return;
      case FormulaOp::kUntil:
      case FormulaOp::kThen: {
        // q at t' in [k+lo, k+hi]; p at t'' in [k, t'), so only after row t'' + 1, and only
        // once the first t' (row k + lo) has arrived.
        // A temporal left operand reads ahead to t' <= e, which these reads do not describe
        // (its NaN would count a row late); only F G / G F of such a U reach here (Last).
        if (!State(n.a)) {
          Fail("`U` or `T` with a temporal left operand");
          return;
        }
        const std::int64_t lo = n.op == FormulaOp::kUntil && n.bounded ? n.lo : 0;
        const bool open = ray || n.op == FormulaOp::kThen || !n.bounded;
        if (open) {
          Reads(n.b, k + lo, true);
        } else {
          AddReads(n.b, k + lo, k + n.hi, 0, 0);
        }
        // A U[l,0] reads p nowhere (t'' < t' = t), also from every position of a ray.
        if (n.op == FormulaOp::kUntil && n.bounded && n.hi == 0) return;
        AddReads(n.a, k, open ? kEndless : k + n.hi - 1, 1, k + lo);
        return;
      }
      default:
        return;
    }
  }

  // True when read `a` reports every NaN read `b` does, no later: the same atom, read at every
  // step of b's range as soon as its row arrives.
  static bool Covers(const Read& a, const Read& b) {
    return a.var == b.var && a.delay == 0 && a.start == 0 && a.lo <= b.lo && a.hi >= b.hi;
  }

  // One sticky flag per first row `start` (0 for most reads): set when a read step is NaN.
  void Nan() {
    std::vector<Read> reads;
    for (const Read& r : reads_) {
      bool covered = false;
      for (const Read& o : reads_) covered = covered || ((o < r || r < o) && Covers(o, r));
      if (!covered) reads.push_back(r);
    }
    std::map<std::string, std::string> late;              // values one row late
    std::map<std::int64_t, std::vector<std::string>> by;  // start -> conditions
    for (const Read& r : reads) {
      std::string v = r.var;
      if (r.delay > 0) {
        auto it = late.find(r.var);
        if (it == late.end()) {
          const std::string reg = Member("0.0");
          plan_.post.push_back(fmt::format("{} = {};", reg, v));
          it = late.emplace(r.var, reg).first;
        }
        v = it->second;
      }
      // Row e brings step e - delay, read when it lies in [lo, hi].
      std::string c = fmt::format("{0} != {0}", v);
      if (r.lo + r.delay > 0) c += fmt::format(" && e >= {}u", r.lo + r.delay);
      if (r.hi != kEndless) c += fmt::format(" && e <= {}u", r.hi + r.delay);
      if (r.lo + r.delay > 0 || r.hi != kEndless) plan_.uses_step = true;
      by[r.start].push_back(c);
    }
    std::string any;
    for (auto& [start, conds] : by) {
      std::string c;
      for (const std::string& x : conds) {
        c += (c.empty() ? "" : " || ") + (conds.size() > 1 ? "(" + x + ")" : x);
      }
      const std::string seen = Member("0.0");
      plan_.body.push_back(fmt::format("{0} = {1} ? 1.0 : {0};", seen, c));
      std::string counts = seen;
      if (start > 0) {
        plan_.uses_step = true;
        counts = Local(fmt::format("e >= {}u ? {} : 0.0", start, seen));
      }
      any = any.empty() ? counts : Local(fmt::format("detail::max_fast({}, {})", any, counts));
    }
    plan_.nan = any.empty() ? "false" : any + " != 0";
  }

  // ---- dead code -------------------------------------------------------------------------

  // The register or local a line assigns ("" for none).
  static std::string Defined(const std::string& line) {
    static const std::regex assign(R"(^(?:const double )?(\w+) = )");
    std::smatch m;
    return std::regex_search(line, m, assign) ? m[1].str() : "";
  }

  // Drops the locals and registers that nothing reads (folded constants leave some), so that
  // the header has no unused variables; then whether `e` is still read.
  void Prune() {
    static const std::regex word(R"(\w+)");
    auto words = [](const std::string& text, const std::string& except, auto&& add) {
      for (std::sregex_iterator it(text.begin(), text.end(), word), end; it != end; ++it) {
        if (it->str() != except) add(it->str());
      }
    };
    for (bool changed = true; changed;) {
      changed = false;
      std::set<std::string> read;
      auto add = [&](const std::string& w) { read.insert(w); };
      words(plan_.value, "", add);
      words(plan_.nan, "", add);
      for (const auto* lines : {&plan_.body, &plan_.post}) {
        for (const std::string& line : *lines) {
          const std::string d = Defined(line);
          words(line.substr(line.find(" = ") + 3), d, add);
        }
      }
      for (auto* lines : {&plan_.body, &plan_.post}) {
        const std::size_t before = lines->size();
        lines->erase(std::remove_if(lines->begin(), lines->end(),
                                    [&](const std::string& line) {
                                      const std::string d = Defined(line);
                                      return !d.empty() && read.count(d) == 0;
                                    }),
                     lines->end());
        changed = changed || lines->size() != before;
      }
      auto& members = plan_.members;
      members.erase(
          std::remove_if(members.begin(), members.end(),
                         [&](const MonitorPlan::Member& m) { return read.count(m.name) == 0; }),
          members.end());
    }
    bool step = false;
    auto find_e = [&](const std::string& w) { step = step || w == "e"; };
    words(plan_.value, "", find_e);
    words(plan_.nan, "", find_e);
    for (const auto* lines : {&plan_.body, &plan_.post}) {
      for (const std::string& line : *lines) words(line, "", find_e);
    }
    plan_.uses_step = step;
  }

  const Model& model_;
  const bool rho_inf_;
  MonitorPlan plan_;
  bool ok_ = true;
  NodeId next_ = 0;
  std::map<NodeId, std::string> cur_, last_, past_;
  KernelPlan kernel_;
  std::map<std::pair<NodeId, std::int64_t>, std::string> at_;
  std::map<std::tuple<NodeId, std::int64_t, bool>, std::string> agg_;
  std::set<Read> reads_;
};

}  // namespace

MonitorPlan PlanMonitor(const Model& model, NodeId root) { return Builder(model).Build(root); }

}  // namespace tltl
