// The one recurrence emitter (recurrence.h). The linear class runs one backward sweep: per
// step the atoms, then every formula node children-first by a min/max recurrence
// (docs/codegen.md derives them from the semantics). The other classes run column by column
// (one window end at a time) in caller work memory. Every min/max, constant and buffer
// access is spelled by the algebra, so the exact, batch and generic kernels share this text.
#include "recurrence.h"

#include <algorithm>

#include <fmt/format.h>

namespace tltl {

namespace {

std::string L(Role role, NodeId id) { return LocalName(role, id); }

constexpr const char* kRho = "detail::rho_max";
constexpr const char* kNegRho = "-detail::rho_max";
constexpr const char* kInf = "detail::inf";
constexpr const char* kNegInf = "-detail::inf";

}  // namespace

std::string RecurrenceEmitter::Val(NodeId id) const {
  const FormulaNode& n = Node(id);
  // A loop reads the values of another loop's nodes from their arrays.
  const int pass = plan_.pass_of[id];
  if (pass >= 0 && static_cast<std::size_t>(pass) != pass_) {
    return al_.Get(L(Role::kStepValues, id), loop_.forward ? "n - 1 - i" : "i");
  }
  switch (n.op) {
    case FormulaOp::kTrue:
      return al_.Const(kRho);
    case FormulaOp::kFalse:
      return al_.Const(kNegRho);
    case FormulaOp::kAtom:
      return al_.Atom(n.a);
    case FormulaOp::kEventually:
    case FormulaOp::kAlways:
      if (!n.bounded) return al_.State(L(Role::kAccum, id));
      return L(Role::kValue, id);
    case FormulaOp::kUntil:
    case FormulaOp::kThen:
      // Its state's value after the step, when that is its value (top_layer.h, ValueIsState).
      if (!ValueIsState(plan_, id)) return L(Role::kValue, id);
      return al_.State(L(n.op == FormulaOp::kUntil ? Role::kUntil : Role::kThenValue, id));
    default:
      return L(Role::kValue, id);
  }
}

std::string RecurrenceEmitter::Lo(NodeId id) const {
  const bool clamped = plan_.node(id).clamped && Node(id).lo > 0;
  return clamped ? L(Role::kLowBound, id) : std::to_string(Node(id).lo);
}

std::string RecurrenceEmitter::Hi(NodeId id) const {
  return plan_.node(id).clamped ? L(Role::kHighBound, id) : std::to_string(Node(id).hi);
}

std::string RecurrenceEmitter::Width(NodeId id) const {
  const NodePlan& p = plan_.node(id);
  return p.clamped ? L(Role::kWidthBound, id) : std::to_string(p.width);
}

void RecurrenceEmitter::SweepState() const {
  Extent offset;  // in values, for buffers in work memory
  auto buffer = [&](Role role, NodeId id, const Extent& size, const char* init) {
    al_.DeclareBuffer(code_, L(role, id), size, offset, plan_.stack_buffers, al_.Const(init));
    offset.Add(size);
  };
  // `bound + 1` values: a constant, or a clamped bound's variable and 1.
  auto plus_one = [&](NodeId id, const std::string& bound, std::int64_t value) {
    return plan_.node(id).clamped ? Extent{1, bound} : Extent{value + 1, ""};
  };
  // Huge time bounds: the clamped bounds, min(bound, n), first (see PlanBufferSize).
  auto clamp = [&](Role role, NodeId id, std::int64_t bound) {
    if (bound == 0) {  // (n < 0 would draw -Wtype-limits)
      code_.Linef("const std::size_t {} = 0;  // clamped to n", L(role, id));
      return;
    }
    code_.Linef("const std::size_t {0} = n < {1} ? n : {1};  // clamped to n", L(role, id), bound);
  };
  for (NodeId id : plan_.kernel.nodes) {
    const FormulaNode& n = Node(id);
    if (!plan_.node(id).clamped) continue;
    if (n.op == FormulaOp::kUntil) {
      if (n.lo > 0) clamp(Role::kLowBound, id, n.lo);
      clamp(Role::kHighBound, id, n.hi);
    } else {
      clamp(Role::kWidthBound, id, plan_.node(id).width);
      if (n.lo > 0) clamp(Role::kLowBound, id, n.lo);
    }
  }
  for (NodeId id : plan_.kernel.nodes) {
    const FormulaNode& n = Node(id);
    const NodePlan& p = plan_.node(id);
    if (Skipped(id)) continue;
    switch (n.op) {
      case FormulaOp::kNext:
        al_.DeclareState(code_, L(Role::kNext, id), al_.Const(kNegRho));
        break;
      case FormulaOp::kEventually:
      case FormulaOp::kAlways: {
        const char* identity = n.op == FormulaOp::kEventually ? kNegInf : kInf;
        if (!n.bounded) {
          al_.DeclareState(code_, L(Role::kAccum, id), al_.Const(identity));
        } else if (p.window == WindowAlgo::kVanHerk) {
          // The current block's values and the previous block's suffix reductions (see
          // VanHerkStep), the block's running reduction, and for l > 0 a ring of the last
          // l + 1 window values.
          buffer(Role::kShift, id, plus_one(id, Width(id), p.width), identity);
          al_.DeclareState(code_, L(Role::kRun, id), al_.Const(identity));
          // The single-trajectory kernels count the step's position in its block, (n - 1 - i)
          // % W, instead of dividing (BlockEnds advances it); the batch kernel keeps the
          // division, with which clang 14 vectorizes its lane loop (VanHerkStep).
          if (!al_.Lanes()) {
            code_.Linef("std::size_t {} = 0;  // position in the block", L(Role::kPos, id));
          }
          if (n.lo > 0) buffer(Role::kRing, id, plus_one(id, Lo(id), n.lo), identity);
        } else {
          buffer(Role::kShift, id, plus_one(id, Hi(id), n.hi), identity);
        }
        break;
      }
      case FormulaOp::kUntil:
        if (!n.bounded) {
          al_.DeclareState(code_, L(Role::kUntil, id), al_.Const(kNegInf));
        } else {
          buffer(Role::kShift, id, plus_one(id, Hi(id), n.hi), kInf);
          buffer(Role::kShiftRight, id, plus_one(id, Hi(id), n.hi), kNegInf);
        }
        break;
      case FormulaOp::kThen:
        al_.DeclareState(code_, L(Role::kThenMax, id), al_.Const(kNegInf));
        al_.DeclareState(code_, L(Role::kThenValue, id), al_.Const(kNegInf));
        break;
      default:
        break;
    }
  }
  // The values later loops read: n each, after the buffers (never on the stack: a formula
  // with several loops keeps its buffers in work memory).
  for (NodeId id : plan_.stored) buffer(Role::kStepValues, id, Extent{0, "n"}, "0.0");
}

void RecurrenceEmitter::Store() const {
  for (NodeId id : loop_.stored) {
    code_.Line(al_.Set(L(Role::kStepValues, id), loop_.forward ? "n - 1 - i" : "i", Val(id)));
  }
}

void RecurrenceEmitter::NanFlagUpdate() const {
  // Each loop checks its share of the flagged atoms (lower.cc, PlanLoopInputs).
  const auto& last = plan_.flagged_but_last;
  const std::vector<NodeId>& flagged = loop_.flagged;
  if (flagged.empty()) return;
  // `|`, not `||`: no branches. std::isunordered tests two values with one compare
  // instruction (vcmpunordpd), where `p != p` needs one per value. The first term is an int
  // so that clang's -Wbitwise-instead-of-logical does not object to bool | bool. An atom
  // checked at every step but the last (see PlanNanFlag) enters as `(i + 1 < n ? p : 0.0)`:
  // a select on the step index, which both compilers keep branch-free (a separate
  // `static_cast<int>(i + 1 < n) & ...` term made g++ 12 branch and not vectorize the lanes).
  std::vector<std::string> terms;
  for (NodeId j : flagged) {
    const bool argument = args_ != nullptr && args_->arg_only[j];  // NaN exactly when p is
    const std::string p = L(argument ? Role::kArgument : Role::kAtom, j);
    const bool but_last = std::find(last.begin(), last.end(), j) != last.end();
    terms.push_back(but_last ? fmt::format("(i + 1 < n ? {} : 0.0)", p) : p);
  }
  std::string any;
  for (std::size_t k = 0; k < terms.size(); k += 2) {
    if (!any.empty()) any += " | ";
    if (k + 1 < terms.size()) {
      const std::string pair = fmt::format("std::isunordered({}, {})", terms[k], terms[k + 1]);
      any += k == 0 ? "static_cast<int>(" + pair + ")" : pair;
    } else {
      any += fmt::format("({0} != {0})", terms[k]);
    }
  }
  const std::string flag = al_.State("nan_seen");
  code_.Linef("{0} = detail::nan_flag({0}, {1});", flag, any);
}

void RecurrenceEmitter::Step() const {
  for (NodeId id : plan_.kernel.nodes) {
    if (InLoop(id)) StepNode(id);
  }
  // X nodes remember their operand for the step before.
  for (NodeId id : plan_.kernel.nodes) {
    const FormulaNode& n = Node(id);
    if (n.op == FormulaOp::kNext && InLoop(id)) {
      code_.Linef("{} = {};", al_.State(L(Role::kNext, id)), Val(n.a));
    }
  }
}

void RecurrenceEmitter::StepNode(NodeId id) const {
  const FormulaNode& n = Node(id);
  if (IsLeaf(n.op)) return;
  const NodePlan& p = plan_.node(id);
  const bool fast = p.covered;  // see PlanNanFlag
  const std::string T = al_.Type();
  const std::string f = L(Role::kValue, id);
  const std::string a = Val(n.a);
  const std::string b = IsBinary(n.op) ? Val(n.b) : "";
  switch (n.op) {
    case FormulaOp::kNot:
      code_.Linef("const {} {} = {};", T, f, al_.Neg(a));
      break;
    case FormulaOp::kAnd:
      code_.Linef("const {} {} = {};", T, f, al_.Min(a, b, fast));
      break;
    case FormulaOp::kOr:
      code_.Linef("const {} {} = {};", T, f, al_.Max(a, b, fast));
      break;
    case FormulaOp::kImplies:
      code_.Linef("const {} {} = {};", T, f, al_.Max(al_.Neg(a), b, fast));
      break;
    case FormulaOp::kNext:
      code_.Linef("const {} {} = {};  // the operand one step later", T, f,
                  al_.State(L(Role::kNext, id)));
      break;
    case FormulaOp::kEventually:
    case FormulaOp::kAlways: {
      const bool ev = n.op == FormulaOp::kEventually;
      if (!n.bounded) {
        const std::string g = al_.State(L(Role::kAccum, id));
        code_.Linef("{} = {};", g, Op(ev, a, g, fast));
        break;
      }
      if (p.window == WindowAlgo::kVanHerk) {
        VanHerkStep(id);
        break;
      }
      const std::string buf = L(Role::kShift, id), r = L(Role::kScan, id);
      Shift(buf, std::to_string(n.hi), a);
      code_.Linef("{} {} = {};", T, r, al_.Get(buf, std::to_string(n.lo)));
      if (n.hi > n.lo) {
        code_.Linef("for (std::size_t k = {}; k <= {}; ++k) {} = {};", n.lo + 1, n.hi, r,
                    Op(ev, r, al_.Get(buf, "k"), fast));
      }
      if (!plan_.rho_inf && n.lo > 0) {
        code_.Linef("const {} {} = rem < {} ? {} : {};  // empty window", T, f, n.lo,
                    al_.Const(ev ? kNegRho : kRho), r);
      } else {
        code_.Linef("const {} {} = {};", T, f, r);
      }
      break;
    }
    case FormulaOp::kUntil:
      if (!n.bounded) {
        // v = max over t' > i of min(q_t', p_i .. p_{t'-1});  u = max(q_i, v). At the last
        // step u is still its initial -inf, so min(p, u) is -inf already unless p is NaN,
        // which only matters when p is not NaN-covered.
        // A covered left operand whose last value is not in the flag (nan_at_last): the exact
        // kernels put the state first, min_fast(u, p) = (p < u ? p : u), which is u = -inf at
        // the last step even when p is NaN (their results add 0.0, so the operand order of a
        // min cannot change a zero's sign in what they return); the generic evaluation,
        // whose ties pick the first operand's code, keeps the select.
        const std::string u = al_.State(L(Role::kUntil, id)), v = L(Role::kUntilStep, id);
        const bool last_nan = plan_.node(n.a).nan_at_last;
        if (fast && last_nan && al_.Exact()) {
          code_.Linef("const {} {} = {};", T, v, al_.Min(u, a, fast));
        } else if (fast && !last_nan) {
          code_.Linef("const {} {} = {};", T, v, al_.Min(a, u, fast));
        } else {
          code_.Linef("const {} {} = i + 1 == n ? {} : {};", T, v, al_.Const(kNegInf),
                      al_.Min(a, u, fast));
        }
        code_.Linef("{} = {};", u, al_.Max(b, v, fast));
        if (!ValueIsState(plan_, id)) {  // rho_max finite; else the value is u (Val)
          code_.Linef("const {} {} = {};", T, f,
                      al_.Max(al_.Min(b, al_.Const(kRho), fast), v, fast));
        }
      } else {
        const std::string left = L(Role::kShift, id), right = L(Role::kShiftRight, id);
        const std::string run = L(Role::kRun, id), r = L(Role::kScan, id);
        Shift(left, Hi(id), a);
        Shift(right, Hi(id), b);
        // run: min of p over [i, i + k), +rho_max while empty.
        code_.Linef("{} {} = {};", T, run, al_.Const(kRho));
        if (n.lo > 0) {
          code_.Linef("for (std::size_t k = 0; k < {}; ++k) {} = k == 0 ? {} : {};", Lo(id), run,
                      al_.Get(left, "k"), al_.Min(run, al_.Get(left, "k"), fast));
        }
        code_.Linef("{} {} = {};", T, r, al_.Const(kNegInf));
        code_.Open(fmt::format("for (std::size_t k = {}; k <= {}; ++k) {{", Lo(id), Hi(id)));
        code_.Linef("const {} term = {};", T, al_.Min(al_.Get(right, "k"), run, fast));
        code_.Linef("{} = {};", r,
                    al_.Max(r, fmt::format("k <= rem ? term : {}", al_.Const(kNegInf)), fast));
        code_.Linef("{} = k == 0 ? {} : {};", run, al_.Get(left, "k"),
                    al_.Min(run, al_.Get(left, "k"), fast));
        code_.Close();
        if (!plan_.rho_inf && n.lo > 0) {
          code_.Linef("const {} {} = rem < {} ? {} : {};  // empty window", T, f, n.lo,
                      al_.Const(kNegRho), r);
        } else {
          code_.Linef("const {} {} = {};", T, f, r);
        }
      }
      break;
    case FormulaOp::kThen: {
      // v = max over t' > i of min(q_t', max of p over [i, t'));  m = max of q over [i, n).
      const std::string m = al_.State(L(Role::kThenMax, id));
      const std::string v = al_.State(L(Role::kThenValue, id));
      const bool last_nan = plan_.node(n.a).nan_at_last;
      if (fast && last_nan && al_.Exact()) {  // m is -inf at the last step (see U)
        code_.Linef("{} = {};", v, al_.Max(al_.Min(m, a, fast), v, fast));
      } else if (fast && !last_nan) {  // m and v are still -inf at the last step (see U)
        code_.Linef("{} = {};", v, al_.Max(al_.Min(a, m, fast), v, fast));
      } else {
        code_.Linef("{} = i + 1 == n ? {} : {};", v, al_.Const(kNegInf),
                    al_.Max(al_.Min(a, m, fast), v, fast));
      }
      code_.Linef("{} = {};", m, al_.Max(b, m, fast));
      // The term t' = i is min(q_i, -rho_max): -rho_max, or NaN when q_i is NaN. With
      // rho_max infinite and q_i's NaN in the flag, it never changes the max.
      if (!ValueIsState(plan_, id)) {  // else (fast, rho_max infinite) the value is v (Val)
        code_.Linef("const {} {} = {};", T, f,
                    al_.Max(al_.Min(b, al_.Const(kNegRho), fast), v, fast));
      }
      break;
    }
    default:
      break;
  }
}

// One step of a van Herk/Gil-Werman window reduction of F[l,h] / G[l,h] (width W = h-l+1).
// Steps are cut into blocks of W in sweep order; pos is the step's position in its block.
// b[0..pos] holds the block's values so far (run is their reduction) and b[pos+1..W-1] the
// previous block's suffix reductions, i.e. exactly its times still in the window; b[W] is
// the identity. So the reduction over [i, i+W-1] (truncated at n-1) is op(run, b[pos+1]),
// and F[l,h] at step i is that value at step i + l, which a ring of l + 1 values delays.
// The window's values are a partition of it, so the soft min/max see each value once.
void RecurrenceEmitter::VanHerkStep(NodeId id) const {
  const FormulaNode& n = Node(id);
  const NodePlan& p = plan_.node(id);
  const bool ev = n.op == FormulaOp::kEventually;
  const bool fast = p.covered;
  const std::string T = al_.Type();
  const std::string a = Val(n.a);
  const std::string buf = L(Role::kShift, id), pos = L(Role::kPos, id);
  const std::string run = al_.State(L(Role::kRun, id)), w = L(Role::kWindow, id);
  if (al_.Lanes()) {
    code_.Linef("const std::size_t {} = (n - 1 - i) % {};  // position in the block", pos,
                Width(id));
  }
  code_.Line(al_.Set(buf, pos, a));
  if (al_.Exact() && !al_.Lanes()) {
    // The block's first value restarts the run: op(a, identity) is a, and BlockEnds resets the
    // run to the identity when a block is complete. A select on the position here made
    // clang 14's run a chain of a masked move and the min at every step (F G[0,10] 1.5x
    // slower than g++, docs/benchmarks.md). NaN-covered, the run is the first operand: with
    // `op(a, run)` (a on a tie) g++ 12 put the new run in the register of a and moved it back
    // at every step (a vmovsd merge on the run's chain: G[0,100] 1.4x slower than `op(run,
    // a)`, the run on a tie). The two differ only on a tie of +0 and -0, which no exact
    // kernel's result tells apart (`+ 0.0`).
    code_.Linef("{} = {};", run, fast ? Op(ev, run, a, fast) : Op(ev, a, run, fast));
  } else if (al_.Exact()) {
    // In the lanes, selecting the operand (an integer condition) keeps the min/max one
    // instruction; `pos == 0 ? a : op(a, run)` became a branch on the data under g++ 12
    // (docs/benchmarks.md, "No cliffs").
    const std::string identity = al_.Const(ev ? kNegInf : kInf);
    code_.Linef("{} = {};", run,
                Op(ev, a, fmt::format("{} == 0 ? {} : {}", pos, identity, run), fast));
  } else {
    code_.Linef("{} = {} == 0 ? {} : {};", run, pos, a, Op(ev, a, run, fast));
  }
  code_.Linef("const {} {} = {};", T, w, Op(ev, run, al_.Get(buf, pos + " + 1"), fast));
  std::string value = w;
  if (n.lo > 0) {
    const std::string ring = p.clamped ? fmt::format("({} + 1)", Lo(id)) : std::to_string(n.lo + 1);
    const std::string d = L(Role::kRing, id);
    code_.Line(al_.Set(d, fmt::format("(n - 1 - i) % {}", ring), w));
    value = al_.Get(d, fmt::format("(n - i) % {}", ring));  // l steps ago
  }
  const std::string f = L(Role::kValue, id);
  if (!plan_.rho_inf && n.lo > 0) {
    code_.Linef("const {} {} = rem < {} ? {} : {};  // empty window", T, f, n.lo,
                al_.Const(ev ? kNegRho : kRho), value);
  } else {
    code_.Linef("const {} {} = {};", T, f, value);
  }
}

// At the end of a block the values become suffix reductions, for the next block.
void RecurrenceEmitter::BlockEnds() const {
  for (NodeId id : plan_.kernel.nodes) {
    const NodePlan& p = plan_.node(id);
    if (p.window != WindowAlgo::kVanHerk || !InLoop(id)) continue;
    const bool ev = Node(id).op == FormulaOp::kEventually;
    const std::string buf = L(Role::kShift, id), pos = L(Role::kPos, id);
    const std::string last = p.clamped ? Width(id) + " - 1" : std::to_string(p.width - 1);
    const std::string at = al_.Lanes() ? fmt::format("(n - 1 - i) % {}", Width(id)) : pos;
    code_.Open(fmt::format("if ({} == {}) {{  // the block is complete", at, last));
    const std::string update =
        al_.Set(buf, "k", Op(ev, al_.Get(buf, "k + 1"), al_.Get(buf, "k"), p.covered));
    // Its suffix min/max, unless this is the last step (i == 0: every time loop counts down),
    // where no step is left to read them: G[0,100] on its 101 rows (the horizon's clamp)
    // skipped a scan of 100 that was a third to a half of its time (docs/codegen.md, "The
    // linear sweep"). Not `&&` in the block's test: clang 14 then turned the run's restart
    // below into a masked move at every step (F[0,1000] G[0,1000] 25 % slower).
    code_.Open("if (i != 0) {  // a step follows");
    if (al_.Lanes()) {
      code_.Open(fmt::format("for (std::size_t k = {}; k-- > 0;) {{", last));
      code_.Linef("for (std::size_t l = 0; l < {}; ++l) {}", LaneAlgebra::kLanes, update);
      code_.Close();
    } else {
      code_.Linef("for (std::size_t k = {}; k-- > 0;) {}", last, update);
    }
    code_.Close();
    if (al_.Exact() && !al_.Lanes()) {  // the next block's run starts from the identity
      code_.Linef("{} = {};", al_.State(L(Role::kRun, id)), al_.Const(ev ? kNegInf : kInf));
    }
    code_.Close();
    if (!al_.Lanes()) code_.Linef("{0} = {0} == {1} ? 0 : {0} + 1;", pos, last);
  }
}

// Shifts a window buffer one step (position k holds time i + k) and stores `value` at 0.
void RecurrenceEmitter::Shift(const std::string& buf, const std::string& hi,
                              const std::string& value) const {
  if (hi != "0") {
    code_.Linef("for (std::size_t k = {}; k > 0; --k) {}", hi,
                al_.Set(buf, "k", al_.Get(buf, "k - 1")));
  }
  code_.Line(al_.Set(buf, "0", value));
}

// ---- the column evaluation ------------------------------------------------------------

// The value of node `id` at window [a, e] in the column evaluation.
std::string RecurrenceEmitter::CVal(NodeId id, const std::string& a) const {
  const FormulaNode& n = Node(id);
  if (n.op == FormulaOp::kTrue) return al_.Const(kRho);
  if (n.op == FormulaOp::kFalse) return al_.Const(kNegRho);
  if (plan_.kernel.window_independent[id]) return al_.Get(L(Role::kStepValues, id), a);
  return al_.Get(L(Role::kColumn, id), a);
}

void RecurrenceEmitter::Columns(const std::function<void()>& atoms, ColumnOutput output,
                                const std::function<void(NodeId)>& pre_column) const {
  const auto& independent = plan_.kernel.window_independent;
  const auto& arrays = plan_.column_arrays;
  const auto& matrices = plan_.column_matrices;
  if (!matrices.empty() && al_.Type() == "gv")
    code_.Line("const std::size_t tri = n * (n + 1) / 2;");
  for (std::size_t k = 0; k < arrays.size(); ++k) {
    const NodeId id = arrays[k];
    al_.BindArray(code_, L(independent[id] ? Role::kStepValues : Role::kColumn, id), k);
  }
  for (std::size_t k = 0; k < matrices.size(); ++k) {
    al_.BindMatrix(code_, L(Role::kMatrix, matrices[k]), k, arrays.size());
  }
  const auto& pre = plan_.kernel.pre_evaluated;
  // Window-independent nodes: one value per time step, in a forward loop (their past-time
  // operators read only earlier steps; an unbounded S keeps its running value).
  for (NodeId id : plan_.kernel.nodes) {
    const FormulaNode& n = model_.formulas.node(id);
    if (pre[id]) continue;  // its values are the pre-pass's (lower.h, PrePass)
    if (independent[id] && n.op == FormulaOp::kSince && !n.bounded) {
      al_.DeclareState(code_, L(Role::kUntil, id), al_.Const(kNegInf));
    }
    if (independent[id] && n.op == FormulaOp::kSinceThen) {
      al_.DeclareState(code_, L(Role::kUntil, id), al_.Const(kNegInf));
      al_.DeclareState(code_, L(Role::kUntil, id) + "_max", al_.Const(kNegInf));
    }
  }
  code_.Open("for (std::size_t i = 0; i < n; ++i) {");
  atoms();
  for (NodeId id : plan_.kernel.nodes) {
    if (!independent[id] || pre[id]) continue;
    const FormulaNode& n = model_.formulas.node(id);
    if (n.op == FormulaOp::kTrue || n.op == FormulaOp::kFalse) continue;
    if (IsPast(n.op)) {
      PastStep(id, L(Role::kStepValues, id), "i", L(Role::kUntil, id));
      continue;
    }
    const std::string t = L(Role::kStepValues, id);
    const std::string a = n.op == FormulaOp::kAtom ? "" : CVal(n.a, "i");
    const std::string b = IsBinary(n.op) ? CVal(n.b, "i") : "";
    switch (n.op) {
      case FormulaOp::kAtom:
        code_.Line(al_.Set(t, "i", al_.Atom(n.a)));
        break;
      case FormulaOp::kNot:
        code_.Line(al_.Set(t, "i", al_.Neg(a)));
        break;
      case FormulaOp::kAnd:
        code_.Line(al_.Set(t, "i", al_.Min(a, b, false)));
        break;
      case FormulaOp::kOr:
        code_.Line(al_.Set(t, "i", al_.Max(a, b, false)));
        break;
      case FormulaOp::kImplies:
        code_.Line(al_.Set(t, "i", al_.Max(al_.Neg(a), b, false)));
        break;
      default:
        break;
    }
  }
  code_.Close();
  // Every other node, one window end e at a time: column c[a] = rho(node, a, e), a <= e.
  code_.Open("for (std::size_t e = 0; e < n; ++e) {");
  for (NodeId id : plan_.kernel.nodes) {
    if (!independent[id]) Column(id, pre_column);
  }
  const NodeId root = plan_.kernel.root;
  if (output == ColumnOutput::kPrefix) code_.Linef("out[e] = {};", al_.Result(CVal(root, "0")));
  code_.Close();
  // (A time mirror's value is the mirror's at the last position, lower.h, FormulaPlan::reversed.)
  if (output == ColumnOutput::kValue) {
    code_.Linef("return {};", al_.Result(CVal(root, plan_.reversed ? "n - 1" : "0")));
  }
  if (output == ColumnOutput::kSignal) {
    code_.Linef("for (std::size_t a = 0; a < n; ++a) out[a] = {};", al_.Result(CVal(root, "a")));
  }
  if (output == ColumnOutput::kRows) {  // (a time mirror's position a is row n - 1 - a)
    code_.Linef("for (std::size_t a = 0; a < n; ++a) {}",
                al_.Set("pre_out", plan_.reversed ? "n - 1 - a" : "a", CVal(root, "a")));
  }
}

void RecurrenceEmitter::PastStep(NodeId id, const std::string& out, const std::string& i,
                                 const std::string& w) const {
  const FormulaNode& n = model_.formulas.node(id);
  const std::string T = al_.Type();
  auto va = [&](const std::string& k) { return CVal(n.a, k); };
  auto vb = [&](const std::string& k) { return CVal(n.b, k); };
  auto set = [&](const std::string& v) { code_.Line(al_.Set(out, i, v)); };
  // A bounded window's guard (none when l = 0: `i >= 0` would draw -Wtype-limits) and its
  // first step max(i - h, 0).
  auto open_window = [&] {
    code_.Open(n.lo == 0 ? std::string("{") : fmt::format("if ({} >= {}) {{", i, n.lo));
    code_.Line(n.hi == 0
                   ? fmt::format("const std::size_t lo = {};", i)
                   : fmt::format("const std::size_t lo = {0} >= {1} ? {0} - {1} : 0;", i, n.hi));
  };
  switch (n.op) {
    case FormulaOp::kPrevious:
      set(fmt::format("{} == 0 ? {} : {}", i, al_.Const(kNegRho), va(i + " - 1")));
      return;
    case FormulaOp::kOnce:
    case FormulaOp::kHistorically: {
      const bool once = n.op == FormulaOp::kOnce;
      if (!n.bounded) {
        set(fmt::format("{} == 0 ? {} : {}", i, va(i),
                        Op(once, al_.Get(out, i + " - 1"), va(i), false)));
        return;
      }
      // O[l,h], H[l,h] at i: the steps [max(i - h, 0), i - l], or the empty window's constant.
      code_.Open("{");
      code_.Linef("{} r = {};", T, al_.Const(once ? kNegRho : kRho));
      open_window();
      code_.Linef("r = {};", va("lo"));
      code_.Linef("for (std::size_t t = lo + 1; t <= {} - {}; ++t) r = {};", i, n.lo,
                  Op(once, "r", va("t"), false));
      code_.Close();
      set("r");
      code_.Close();
      return;
    }
    case FormulaOp::kSince: {
      // The mirror of U with a left operand read at single steps (UntilColumn): the left
      // operand is past-safe, so its value at a step is the same on every window start.
      if (!n.bounded) {
        // w = max over t' <= i of min(q(t'), min of p over (t', i]); v: the terms t' < i.
        const std::string sw = al_.State(w);
        code_.Open("{");
        code_.Linef("const {} v = {} == 0 ? {} : {};", T, i, al_.Const(kNegInf),
                    al_.Min(va(i), sw, false));
        code_.Linef("{} = {};", sw, al_.Max(vb(i), "v", false));
        set(plan_.rho_inf ? sw : al_.Max(al_.Min(vb(i), al_.Const(kRho), false), "v", false));
        code_.Close();
        return;
      }
      // S[l,h] at i: t' from i - l down to max(i - h, 0), with run = min of p over (t', i].
      code_.Open("{");
      code_.Linef("{} r = {};", T, al_.Const(kNegRho));
      open_window();
      code_.Linef("const std::size_t hi = {} - {};", i, n.lo);
      code_.Linef("{} run = {};", T, al_.Const(kRho));
      code_.Linef("for (std::size_t t = {0}; t > hi; --t) run = t == {0} ? {1} : {2};", i, va("t"),
                  al_.Min("run", va("t"), false));
      code_.Linef("r = {};", al_.Const(kNegInf));
      code_.Open("for (std::size_t t = hi + 1; t-- > lo;) {");
      code_.Linef("r = {};", al_.Max("r", al_.Min(vb("t"), "run", false), false));
      code_.Linef("run = t == {} ? {} : {};", i, va("t"), al_.Min("run", va("t"), false));
      code_.Close();
      code_.Close();
      set("r");
      code_.Close();
      return;
    }
    case FormulaOp::kSinceThen: {
      // T's mirror: max over t' <= i of min(q(t'), max of p over (t', i]), the mirror of
      // UntilColumn's T: v = max over t' < t'' <= i of min(q(t'), p(t'')), m = max of q over
      // the steps before i (`w` and `w_max`).
      const std::string v = al_.State(w), m = al_.State(w + "_max");
      code_.Linef("{} = {} == 0 ? {} : {};", v, i, al_.Const(kNegInf),
                  al_.Max(al_.Min(va(i), m, false), v, false));
      code_.Linef("{} = {};", m, al_.Max(vb(i), m, false));
      set(al_.Max(al_.Min(vb(i), al_.Const(kNegRho), false), v, false));
      return;
    }
    default:
      return;
  }
}

void RecurrenceEmitter::Column(NodeId id, const std::function<void(NodeId)>& pre_column) const {
  if (plan_.kernel.pre_evaluated[id]) {  // its pre-pass on the rows [0, e]
    pre_column(id);
    return;
  }
  if (IsPast(model_.formulas.node(id).op)) {
    // A past operator over a future one: on the window [0, e] its value at a reads its
    // operand's column at a and before, in one forward loop per column.
    code_.Open("{");
    const FormulaNode& n = model_.formulas.node(id);
    if ((n.op == FormulaOp::kSince && !n.bounded) || n.op == FormulaOp::kSinceThen) {
      al_.DeclareState(code_, "w", al_.Const(kNegInf));
    }
    if (n.op == FormulaOp::kSinceThen) al_.DeclareState(code_, "w_max", al_.Const(kNegInf));
    code_.Open("for (std::size_t a = 0; a <= e; ++a) {");
    PastStep(id, L(Role::kColumn, id), "a", "w");
    code_.Close();
    code_.Close();
    return;
  }
  const FormulaNode& n = Node(id);
  auto va = [&](const std::string& a) { return CVal(n.a, a); };
  auto vb = [&](const std::string& a) { return CVal(n.b, a); };
  const std::string c = L(Role::kColumn, id);
  const std::string T = al_.Type();
  switch (n.op) {
    case FormulaOp::kNot:
      code_.Linef("for (std::size_t a = 0; a <= e; ++a) {}", al_.Set(c, "a", al_.Neg(va("a"))));
      break;
    case FormulaOp::kAnd:
    case FormulaOp::kOr:
      code_.Linef("for (std::size_t a = 0; a <= e; ++a) {}",
                  al_.Set(c, "a", Op(n.op == FormulaOp::kOr, va("a"), vb("a"), false)));
      break;
    case FormulaOp::kImplies:
      code_.Linef("for (std::size_t a = 0; a <= e; ++a) {}",
                  al_.Set(c, "a", al_.Max(al_.Neg(va("a")), vb("a"), false)));
      break;
    case FormulaOp::kNext:
      code_.Linef("for (std::size_t a = 0; a < e; ++a) {}", al_.Set(c, "a", va("a + 1")));
      code_.Line(al_.Set(c, "e", al_.Const(kNegRho)));
      break;
    case FormulaOp::kEventually:
    case FormulaOp::kAlways: {
      const bool ev = n.op == FormulaOp::kEventually;
      if (!n.bounded) {
        code_.Line(al_.Set(c, "e", va("e")));
        code_.Linef("for (std::size_t a = e; a-- > 0;) {}",
                    al_.Set(c, "a", Op(ev, va("a"), al_.Get(c, "a + 1"), false)));
        break;
      }
      code_.Open("for (std::size_t a = 0; a <= e; ++a) {");
      code_.Linef("const std::size_t lo = a + {};", n.lo);
      code_.Linef("const std::size_t hi = a + {0} < e ? a + {0} : e;", n.hi);
      code_.Linef("{} r = {};", T, al_.Const(ev ? kNegRho : kRho));
      code_.Open("if (lo <= hi) {");
      code_.Linef("r = {};", va("lo"));
      code_.Linef("for (std::size_t t = lo + 1; t <= hi; ++t) r = {};",
                  Op(ev, "r", va("t"), false));
      code_.Close();
      code_.Line(al_.Set(c, "a", "r"));
      code_.Close();
      break;
    }
    case FormulaOp::kUntil:
    case FormulaOp::kThen:
      UntilColumn(id);
      break;
    default:
      break;
  }
}

void RecurrenceEmitter::UntilColumn(NodeId id) const {
  const FormulaNode& n = Node(id);
  const bool until = n.op == FormulaOp::kUntil;
  const bool inner_max = !until;  // how the left operand is combined
  const std::string empty_inner = al_.Const(until ? kRho : kNegRho);
  const std::string c = L(Role::kColumn, id);
  const std::string T = al_.Type();
  auto va = [&](const std::string& a) { return CVal(n.a, a); };
  auto vb = [&](const std::string& a) { return CVal(n.b, a); };
  const bool safe = plan_.kernel.left_safe[n.a];
  if (plan_.node(id).needs_matrix) {
    // Row e of the matrix: P(a, e) = min (U) / max (T) of rho(p, t'', e) over t'' in [a, e).
    const std::string m = L(Role::kMatrix, id), row = L(Role::kMatrixRow, id);
    al_.BindRow(code_, row, m, "e * (e + 1) / 2");
    code_.Line(al_.Set(row, "e", empty_inner));
    code_.Linef("for (std::size_t a = e; a-- > 0;) {}",
                al_.Set(row, "a",
                        fmt::format("a + 1 == e ? {} : {}", va("a"),
                                    Op(inner_max, va("a"), al_.Get(row, "a + 1"), false))));
    code_.Open("for (std::size_t a = 0; a <= e; ++a) {");
    if (n.bounded) {
      code_.Linef("const std::size_t lo = a + {};", n.lo);
      code_.Linef("const std::size_t hi = a + {0} < e ? a + {0} : e;", n.hi);
    } else {
      code_.Line("const std::size_t lo = a;");
      code_.Line("const std::size_t hi = e;");
    }
    code_.Linef("{} r = {};", T, al_.Const(kNegRho));
    code_.Open("if (lo <= hi) {");
    code_.Linef("r = {};", al_.Min(vb("lo"), al_.Get(m, "lo * (lo + 1) / 2 + a"), false));
    code_.Linef("for (std::size_t t = lo + 1; t <= hi; ++t) r = {};",
                al_.Max("r", al_.Min(vb("t"), al_.Get(m, "t * (t + 1) / 2 + a"), false), false));
    code_.Close();
    code_.Line(al_.Set(c, "a", "r"));
    code_.Close();
    return;
  }
  if (safe && !n.bounded) {
    // The left operand reads nothing past t''+1, so the sweep's recurrence holds per column.
    code_.Open("{");
    if (until) {
      code_.Linef("{} w = {};", T, al_.Const(kNegInf));
      code_.Open("for (std::size_t a = e + 1; a-- > 0;) {");
      code_.Linef("const {} v = a == e ? {} : {};", T, al_.Const(kNegInf),
                  al_.Min(va("a"), "w", false));
      code_.Linef("w = {};", al_.Max(vb("a"), "v", false));
      if (plan_.rho_inf) {
        code_.Line(al_.Set(c, "a", "w"));
      } else {
        code_.Line(al_.Set(c, "a", al_.Max(al_.Min(vb("a"), al_.Const(kRho), false), "v", false)));
      }
    } else {
      code_.Linef("{0} m = {1}, v = {1};", T, al_.Const(kNegInf));
      code_.Open("for (std::size_t a = e + 1; a-- > 0;) {");
      code_.Linef("v = a == e ? {} : {};", al_.Const(kNegInf),
                  al_.Max(al_.Min(va("a"), "m", false), "v", false));
      code_.Linef("m = {};", al_.Max(vb("a"), "m", false));
      code_.Line(al_.Set(c, "a", al_.Max(al_.Min(vb("a"), al_.Const(kNegRho), false), "v", false)));
    }
    code_.Close();
    code_.Close();
    return;
  }
  if (safe) {
    // Bounded U with a left operand read at single steps: a running min per start a.
    code_.Open("for (std::size_t a = 0; a <= e; ++a) {");
    code_.Linef("const std::size_t lo = a + {};", n.lo);
    code_.Linef("const std::size_t hi = a + {0} < e ? a + {0} : e;", n.hi);
    code_.Linef("{} r = {};", T, al_.Const(kNegRho));
    code_.Open("if (lo <= hi) {");
    code_.Linef("{} run = {};", T, al_.Const(kRho));
    code_.Linef("for (std::size_t t = a; t < lo; ++t) run = t == a ? {} : {};", va("t"),
                al_.Min("run", va("t"), false));
    code_.Linef("r = {};", al_.Const(kNegInf));
    code_.Open("for (std::size_t t = lo; t <= hi; ++t) {");
    code_.Linef("r = {};", al_.Max("r", al_.Min(vb("t"), "run", false), false));
    code_.Linef("run = t == a ? {} : {};", va("t"), al_.Min("run", va("t"), false));
    code_.Close();
    code_.Close();
    code_.Line(al_.Set(c, "a", "r"));
    code_.Close();
    return;
  }
  // A temporal left operand with a window-independent right operand: the value for window
  // end e extends the one for e - 1 by the term t' = e (c keeps it between columns).
  code_.Open("{");
  code_.Linef("const {} qe = {};", T, vb("e"));
  code_.Line(al_.Set(c, "e", al_.Min("qe", al_.Const(until ? kRho : kNegRho), false)));
  code_.Linef("{} run = {};", T, al_.Const("0.0"));
  code_.Open("for (std::size_t a = e; a-- > 0;) {");
  code_.Linef("run = a + 1 == e ? {} : {};", va("a"), Op(inner_max, va("a"), "run", false));
  code_.Line(al_.Set(c, "a", al_.Max(al_.Get(c, "a"), al_.Min("qe", "run", false), false)));
  code_.Close();
  code_.Close();
}

}  // namespace tltl
