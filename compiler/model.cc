// The scalar and formula DAGs: interning, constant folding, and the operations' definitions.
#include "model.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

namespace tltl {

int Arity(ScalarOp op) {
  switch (op) {
    case ScalarOp::kConst:
    case ScalarOp::kState:
      return 0;
    case ScalarOp::kAdd:
    case ScalarOp::kSub:
    case ScalarOp::kMul:
    case ScalarOp::kDiv:
    case ScalarOp::kAtan2:
    case ScalarOp::kMin:
    case ScalarOp::kMax:
    case ScalarOp::kPow:
    case ScalarOp::kTruth:
      return 2;
    default:
      return 1;
  }
}

const char* OpName(ScalarOp op) {
  switch (op) {
    case ScalarOp::kConst:
      return "const";
    case ScalarOp::kState:
      return "state";
    case ScalarOp::kNeg:
      return "neg";
    case ScalarOp::kAdd:
      return "+";
    case ScalarOp::kSub:
      return "-";
    case ScalarOp::kMul:
      return "*";
    case ScalarOp::kDiv:
      return "/";
    case ScalarOp::kSquare:
      return "square";
    case ScalarOp::kAbs:
      return "abs";
    case ScalarOp::kSqrt:
      return "sqrt";
    case ScalarOp::kExp:
      return "exp";
    case ScalarOp::kLog:
      return "log";
    case ScalarOp::kSin:
      return "sin";
    case ScalarOp::kCos:
      return "cos";
    case ScalarOp::kTan:
      return "tan";
    case ScalarOp::kAtan2:
      return "atan2";
    case ScalarOp::kMin:
      return "min";
    case ScalarOp::kMax:
      return "max";
    case ScalarOp::kPow:
      return "pow";
    case ScalarOp::kTruth:
      return "truth";
  }
  return "?";
}

double ApplyOp(ScalarOp op, double a, double b) {
  switch (op) {
    case ScalarOp::kConst:
    case ScalarOp::kState:
      return a;
    case ScalarOp::kNeg:
      return -a;
    case ScalarOp::kAdd:
      return a + b;
    case ScalarOp::kSub:
      return a - b;
    case ScalarOp::kMul:
      return a * b;
    case ScalarOp::kDiv:
      return a / b;
    case ScalarOp::kSquare:
      return a * a;
    case ScalarOp::kAbs:
      return std::fabs(a);
    case ScalarOp::kSqrt:
      return std::sqrt(a);
    case ScalarOp::kExp:
      return std::exp(a);
    case ScalarOp::kLog:
      return std::log(a);
    case ScalarOp::kSin:
      return std::sin(a);
    case ScalarOp::kCos:
      return std::cos(a);
    case ScalarOp::kTan:
      return std::tan(a);
    case ScalarOp::kAtan2:
      return std::atan2(a, b);
    // NaN-propagating, unlike std::fmin: a NaN state must never turn into a finite value.
    case ScalarOp::kMin:
      return (a != a || b != b) ? a + b : (b < a ? b : a);
    case ScalarOp::kMax:
      return (a != a || b != b) ? a + b : (b > a ? b : a);
    case ScalarOp::kPow:
      return std::pow(a, b);
    // A Boolean component: 1 (any value above 0.5) is true, +b; 0 is false, -b; NaN stays.
    case ScalarOp::kTruth:
      return a > 0.5 ? b : (a <= 0.5 ? -b : a);
  }
  return a;
}

namespace {

std::size_t Mix(std::size_t h, std::uint64_t v) {
  // splitmix64-style mixing of one more word into the hash.
  v += 0x9e3779b97f4a7c15ull + h;
  v = (v ^ (v >> 30)) * 0xbf58476d1ce4e5b9ull;
  v = (v ^ (v >> 27)) * 0x94d049bb133111ebull;
  return static_cast<std::size_t>(v ^ (v >> 31));
}

}  // namespace

std::size_t ScalarGraph::KeyHash::operator()(const Key& k) const noexcept {
  std::size_t h = Mix(static_cast<std::size_t>(k.op), k.value_bits);
  h = Mix(h, k.index);
  return Mix(h, (static_cast<std::uint64_t>(k.a) << 32) | k.b);
}

std::size_t FormulaGraph::KeyHash::operator()(const Key& k) const noexcept {
  std::size_t h = Mix(static_cast<std::size_t>(k.op) * 2 + k.bounded,
                      (static_cast<std::uint64_t>(k.a) << 32) | k.b);
  h = Mix(h, static_cast<std::uint64_t>(k.lo));
  return Mix(h, static_cast<std::uint64_t>(k.hi));
}

NodeId ScalarGraph::Intern(const ScalarNode& node) {
  std::uint64_t bits;
  std::memcpy(&bits, &node.value, sizeof bits);
  Key key{bits, node.index, node.a, node.b, node.op};
  auto [it, inserted] = index_.try_emplace(key, static_cast<NodeId>(nodes_.size()));
  if (inserted) nodes_.push_back(node);
  return it->second;
}

NodeId ScalarGraph::Const(double value) {
  ScalarNode n;
  n.op = ScalarOp::kConst;
  n.value = value;
  return Intern(n);
}

NodeId ScalarGraph::State(std::uint32_t index) {
  ScalarNode n;
  n.op = ScalarOp::kState;
  n.index = index;
  return Intern(n);
}

NodeId ScalarGraph::Apply(ScalarOp op, NodeId a, NodeId b) {
  int arity = Arity(op);
  if (arity == 1) b = 0;
  bool constant = IsConst(a) && (arity == 1 || IsConst(b));
  if (constant) return Const(ApplyOp(op, ConstValue(a), arity == 2 ? ConstValue(b) : 0));
  ScalarNode n;
  n.op = op;
  n.a = a;
  n.b = b;
  return Intern(n);
}

bool IsTemporal(FormulaOp op) { return IsFuture(op) || IsPast(op); }

bool IsFuture(FormulaOp op) {
  switch (op) {
    case FormulaOp::kNext:
    case FormulaOp::kEventually:
    case FormulaOp::kAlways:
    case FormulaOp::kUntil:
    case FormulaOp::kThen:
      return true;
    default:
      return false;
  }
}

bool IsPast(FormulaOp op) {
  switch (op) {
    case FormulaOp::kPrevious:
    case FormulaOp::kOnce:
    case FormulaOp::kHistorically:
    case FormulaOp::kSince:
    case FormulaOp::kSinceThen:
      return true;
    default:
      return false;
  }
}

bool IsBinary(FormulaOp op) {
  return op == FormulaOp::kAnd || op == FormulaOp::kOr || op == FormulaOp::kImplies ||
         op == FormulaOp::kUntil || op == FormulaOp::kThen || op == FormulaOp::kSince ||
         op == FormulaOp::kSinceThen;
}

bool IsLeaf(FormulaOp op) {
  return op == FormulaOp::kTrue || op == FormulaOp::kFalse || op == FormulaOp::kAtom;
}

FormulaOp TimeMirrorOp(FormulaOp op) {
  switch (op) {
    case FormulaOp::kNext:
      return FormulaOp::kPrevious;
    case FormulaOp::kPrevious:
      return FormulaOp::kNext;
    case FormulaOp::kEventually:
      return FormulaOp::kOnce;
    case FormulaOp::kOnce:
      return FormulaOp::kEventually;
    case FormulaOp::kAlways:
      return FormulaOp::kHistorically;
    case FormulaOp::kHistorically:
      return FormulaOp::kAlways;
    case FormulaOp::kUntil:
      return FormulaOp::kSince;
    case FormulaOp::kSince:
      return FormulaOp::kUntil;
    case FormulaOp::kThen:
      return FormulaOp::kSinceThen;
    case FormulaOp::kSinceThen:
      return FormulaOp::kThen;
    default:
      return op;
  }
}

FormulaGraph FormulaGraph::TimeMirror() const {
  // The mirror is one to one on operators, so no two mirrored nodes merge and each Add
  // returns the node's own id.
  FormulaGraph out;
  for (FormulaNode n : nodes_) {
    n.op = TimeMirrorOp(n.op);
    out.Add(n);
  }
  return out;
}

NodeId FormulaGraph::Add(FormulaNode node) {
  bool binary = IsBinary(node.op);
  bool unary = !binary && !IsLeaf(node.op);
  if (!binary) node.b = 0;
  if (node.op == FormulaOp::kTrue || node.op == FormulaOp::kFalse) node.a = 0;
  if (!node.bounded) node.lo = node.hi = 0;
  node.depth = 1;
  node.past = IsPast(node.op);
  node.future = IsFuture(node.op);
  if (binary || unary) {
    node.depth = 1 + nodes_[node.a].depth;
    node.past = node.past || nodes_[node.a].past;
    node.future = node.future || nodes_[node.a].future;
  }
  if (binary) {
    node.depth = std::max(node.depth, 1 + nodes_[node.b].depth);
    node.past = node.past || nodes_[node.b].past;
    node.future = node.future || nodes_[node.b].future;
  }
  node.temporal = node.past || node.future;
  Key key{node.lo, node.hi, node.a, node.b, node.op, node.bounded};
  auto [it, inserted] = index_.try_emplace(key, static_cast<NodeId>(nodes_.size()));
  if (inserted) nodes_.push_back(node);
  return it->second;
}

std::string Model::ComponentName(std::uint32_t i) const {
  for (const Field& f : fields) {
    if (i >= f.offset && i < f.offset + f.size) {
      return f.is_vector ? fmt::format("{}[{}]", f.name, i - f.offset) : f.name;
    }
  }
  return fmt::format("s[{}]", i);
}

bool Model::IsBoolean(std::uint32_t i) const {
  for (const Field& f : fields) {
    if (i >= f.offset && i < f.offset + f.size) return f.boolean;
  }
  return false;
}

std::vector<bool> Model::Reachable(NodeId root) const { return Reachable(root, {}); }

std::vector<bool> Model::Reachable(NodeId root, const std::vector<bool>& stop) const {
  const auto& nodes = formulas.nodes();
  std::vector<bool> reach(nodes.size(), false);
  reach[root] = true;
  for (std::size_t id = nodes.size(); id-- > 0;) {
    if (!reach[id] || IsLeaf(nodes[id].op) || (id < stop.size() && stop[id])) continue;
    reach[nodes[id].a] = true;
    if (IsBinary(nodes[id].op)) reach[nodes[id].b] = true;
  }
  return reach;
}

std::vector<NodeId> Model::AtomsOf(NodeId root) const {
  std::vector<bool> reach = Reachable(root);
  std::vector<bool> used(atoms.size(), false);
  for (std::size_t id = 0; id < reach.size(); ++id) {
    const FormulaNode& n = formulas.node(static_cast<NodeId>(id));
    if (reach[id] && n.op == FormulaOp::kAtom) used[n.a] = true;
  }
  std::vector<NodeId> out;
  for (NodeId a = 0; a < used.size(); ++a) {
    if (used[a]) out.push_back(a);
  }
  return out;
}

const FormulaDef* Model::FindFormula(std::string_view formula_name) const {
  for (const FormulaDef& f : outputs) {
    if (f.name == formula_name) return &f;
  }
  return nullptr;
}

}  // namespace tltl
