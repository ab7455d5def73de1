// The checked spec: the state layout, the arithmetic as a hash-consed DAG of scalar
// operations, the atoms with their scales, and the formulas as a hash-consed DAG. Both DAGs
// list their nodes children-first, so one forward pass evaluates them.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "diagnostics.h"
#include "interval.h"

namespace tltl {

using NodeId = std::uint32_t;

enum class ScalarOp : std::uint8_t {
  kConst,  // value
  kState,  // state component `index`
  kNeg,
  kAdd,
  kSub,
  kMul,
  kDiv,
  kSquare,  // a * a, from norm and dist (tighter intervals than a * a)
  kAbs,
  kSqrt,
  kExp,
  kLog,
  kSin,
  kCos,
  kTan,
  kAtan2,  // atan2(a, b)
  kMin,
  kMax,
  kPow,
  kTruth,  // a Boolean state component a as a robustness: a > 0.5 ? b : -b (NaN stays NaN)
};

/// Number of operands of an op (0, 1 or 2).
int Arity(ScalarOp op);
/// The spelling of an op in messages and generated code comments ("sqrt", "+", ...).
const char* OpName(ScalarOp op);
/// Applies `op` to operand values (the language's definition of every operation).
double ApplyOp(ScalarOp op, double a, double b);

struct ScalarNode {
  ScalarOp op = ScalarOp::kConst;
  double value = 0;         // kConst
  std::uint32_t index = 0;  // kState
  NodeId a = 0, b = 0;      // operands
};

/// A DAG of scalar operations with structural sharing and constant folding.
class ScalarGraph {
 public:
  NodeId Const(double value);
  NodeId State(std::uint32_t index);
  /// `op` on operands; folds when every operand is a constant.
  NodeId Apply(ScalarOp op, NodeId a, NodeId b = 0);

  bool IsConst(NodeId id) const { return nodes_[id].op == ScalarOp::kConst; }
  double ConstValue(NodeId id) const { return nodes_[id].value; }
  const ScalarNode& node(NodeId id) const { return nodes_[id]; }
  const std::vector<ScalarNode>& nodes() const { return nodes_; }

 private:
  struct Key {
    std::uint64_t value_bits;
    std::uint32_t index, a, b;
    ScalarOp op;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept;
  };
  NodeId Intern(const ScalarNode& node);
  std::vector<ScalarNode> nodes_;
  std::unordered_map<Key, NodeId, KeyHash> index_;
};

enum class FormulaOp : std::uint8_t {
  kTrue,
  kFalse,
  kAtom,  // atoms[a]
  kNot,
  kAnd,
  kOr,
  kImplies,
  kNext,
  kEventually,
  kAlways,
  kUntil,
  kThen,
  kPrevious,      // Y: the past mirror of X
  kOnce,          // O: of F
  kHistorically,  // H: of G
  kSince,         // S: of U
  // The past mirror of T, which the language does not spell: only a formula's time mirror
  // (FormulaGraph::TimeMirror, for the kernels) has it.
  kSinceThen,
};

/// True for X, F, G, U, T, Y, O, H and S.
bool IsTemporal(FormulaOp op);
/// True for the past-time operators Y, O, H and S (and T's mirror).
bool IsPast(FormulaOp op);
/// True for the future-time operators X, F, G, U and T.
bool IsFuture(FormulaOp op);
/// The time mirror of an operator: X and Y, F and O, G and H, U and S, T and its past mirror
/// swapped, the others themselves.
FormulaOp TimeMirrorOp(FormulaOp op);
/// True for the operators with two operands: &&, ||, ->, U, T and S.
bool IsBinary(FormulaOp op);
/// True for true, false and atoms (no operands).
bool IsLeaf(FormulaOp op);

struct FormulaNode {
  FormulaOp op = FormulaOp::kTrue;
  NodeId a = 0, b = 0;   // operands; for kAtom, `a` is the atom index
  bool bounded = false;  // F, G, U, O, H, S with [lo, hi]
  std::int64_t lo = 0, hi = 0;
  int depth = 1;          // longest path to a leaf, counting this node
  bool temporal = false;  // this node or one below it is temporal
  bool past = false;      // this node or one below it is a past-time operator
  bool future = false;    // this node or one below it is a future-time operator
};

/// A DAG of formula nodes with structural sharing.
class FormulaGraph {
 public:
  /// Deepest formula accepted (the interpreter recurses on it).
  static constexpr int kMaxDepth = 1000;

  NodeId Add(FormulaNode node);
  const FormulaNode& node(NodeId id) const { return nodes_[id]; }
  const std::vector<FormulaNode>& nodes() const { return nodes_; }
  /// The same graph with every operator replaced by its time mirror (TimeMirrorOp), node ids
  /// kept: rho(phi, t, a, e; s) = rho(mirror, N-1-t, N-1-e, N-1-a; reversed s).
  FormulaGraph TimeMirror() const;

 private:
  struct Key {
    std::int64_t lo, hi;
    NodeId a, b;
    FormulaOp op;
    bool bounded;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept;
  };
  std::vector<FormulaNode> nodes_;
  std::unordered_map<Key, NodeId, KeyHash> index_;
};

/// How an atom's scale was chosen.
enum class ScaleKind {
  kExplicit,    // `scale w` in the source
  kNormalized,  // width of the margin's interval over the declared bounds
  kUnit,        // 1: normalization off, or a field without bounds, or no state read
  kBoolean,     // 1: a Boolean field, whose robustness is +rho_max or -rho_max
};

/// A comparison `l < r` (or <=, >, >=): robustness margin / scale, read at one time step.
struct Atom {
  NodeId margin = 0;  // r - l for < and <=, l - r for > and >=
  double scale = 1;
  ScaleKind scale_kind = ScaleKind::kUnit;
  std::string unit_reason;  // for kUnit: why not normalized
  bool explicit_scale = false;
  Interval margin_range;  // the margin over the bounds box (whole line when unbounded)
  bool reads_state = false;
  SourceRange range;            // first occurrence
  std::string text;             // source text of the first occurrence
  bool boolean = false;         // a Boolean field: margin = truth(s[component], rho_max)
  std::uint32_t component = 0;  // for a Boolean field: its state component
};

struct Field {
  std::string name;
  SourceRange range;
  std::uint32_t offset = 0;
  std::uint32_t size = 1;
  bool is_vector = false;  // declared with [n]
  bool boolean = false;    // declared `: bool`: values 0 and 1 (docs/language.md)
  bool has_bounds = false;
  double lo = 0, hi = 0;
};

/// A `const` declaration and its folded value (for tools that draw regions or reuse goals).
struct ConstantDef {
  std::string name;
  SourceRange range;  // the name in its declaration
  bool is_vector = false;
  std::vector<double> values;  // one per component
};

/// A `formula` declaration: one robustness kernel.
struct FormulaDef {
  std::string name;
  SourceRange range;  // the name in its declaration
  NodeId root = 0;
  std::string text;  // the source text of its right-hand side
};

struct Model {
  std::string name;
  SourceRange name_range;      // the `spec NAME` declaration's name (empty: from the file name)
  bool name_declared = false;  // the name comes from a `spec` declaration
  std::vector<Field> fields;
  std::uint32_t state_dim = 0;
  ScalarGraph arith;
  std::vector<Atom> atoms;
  FormulaGraph formulas;
  std::vector<FormulaDef> outputs;
  std::vector<ConstantDef> constants;  // in declaration order
  double rho_max = std::numeric_limits<double>::infinity();
  bool normalize = true;

  /// The name of state component i as a CSV header uses it: `q[0]`, or `grip`.
  std::string ComponentName(std::uint32_t i) const;
  /// Whether state component i belongs to a Boolean field (its values are 0 and 1).
  bool IsBoolean(std::uint32_t i) const;
  /// By formula node id: whether `root` reaches the node (one pass, children have smaller ids).
  std::vector<bool> Reachable(NodeId root) const;
  /// The same without passing through the nodes `stop` marks (by node id; they are reached,
  /// their operands only through other nodes).
  std::vector<bool> Reachable(NodeId root, const std::vector<bool>& stop) const;
  /// The atoms `root` uses, ascending.
  std::vector<NodeId> AtomsOf(NodeId root) const;
  /// The formula named `name`, or nullptr.
  const FormulaDef* FindFormula(std::string_view formula_name) const;
};

}  // namespace tltl
