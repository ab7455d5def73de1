// Semantic analysis. Declarations are visited in dependency order (an iterative depth-first
// sort, so long chains of definitions cannot overflow the stack); each expression evaluates
// to a typed Value: a number (a scalar or a vector of scalar DAG nodes) or a formula node.
#include "sema.h"

#include "cpp_identifiers.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

namespace tltl {

namespace {

// A bound in seconds is a whole number of steps when seconds / dt is within this relative
// distance of one (docs/language.md), and at most this many steps.
constexpr double kStepTolerance = 1e-9;
constexpr double kMaxBoundSteps = 1e9;

// Names the generated code uses inside a spec's namespace.
constexpr std::array<std::string_view, 7> kReservedNames = {
    "std", "state_dim", "detail", "fields", "atoms", "Field", "Atom"};

enum class Builtin {
  kNone,
  kAbs,
  kSqrt,
  kExp,
  kLog,
  kSin,
  kCos,
  kTan,
  kAtan2,
  kMin,
  kMax,
  kPow,
  kNorm,
  kDist,
  kDot
};

struct BuiltinInfo {
  std::string_view name;
  Builtin id;
  ScalarOp op;  // element-wise op, where there is one
};

constexpr std::array<BuiltinInfo, 14> kBuiltins = {{
    {"abs", Builtin::kAbs, ScalarOp::kAbs},
    {"sqrt", Builtin::kSqrt, ScalarOp::kSqrt},
    {"exp", Builtin::kExp, ScalarOp::kExp},
    {"log", Builtin::kLog, ScalarOp::kLog},
    {"sin", Builtin::kSin, ScalarOp::kSin},
    {"cos", Builtin::kCos, ScalarOp::kCos},
    {"tan", Builtin::kTan, ScalarOp::kTan},
    {"atan2", Builtin::kAtan2, ScalarOp::kAtan2},
    {"min", Builtin::kMin, ScalarOp::kMin},
    {"max", Builtin::kMax, ScalarOp::kMax},
    {"pow", Builtin::kPow, ScalarOp::kPow},
    {"norm", Builtin::kNorm, ScalarOp::kSqrt},
    {"dist", Builtin::kDist, ScalarOp::kSqrt},
    {"dot", Builtin::kDot, ScalarOp::kMul},
}};

const BuiltinInfo* FindBuiltin(std::string_view name) {
  for (const BuiltinInfo& b : kBuiltins) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

// The text with every run of whitespace (newlines and comments included) as one space.
std::string CollapseSpace(std::string_view text) {
  std::string out;
  bool space = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
      space = true;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      space = true;
      continue;
    }
    if (space && !out.empty()) out += ' ';
    space = false;
    out += c;
  }
  return out;
}

// Edit distance with adjacent transpositions (optimal string alignment), for "did you
// mean" hints: `gaol` is one edit from `goal`.
std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

// A typed result of evaluating an expression.
struct Value {
  enum class Kind { kError, kNumber, kFormula };
  Kind kind = Kind::kError;
  std::vector<NodeId> comps;  // kNumber: one per component
  bool is_vector = false;     // kNumber
  NodeId formula = 0;         // kFormula

  static Value Error() { return {}; }
  static Value Scalar(NodeId id) {
    Value v;
    v.kind = Kind::kNumber;
    v.comps = {id};
    return v;
  }
  static Value Vector(std::vector<NodeId> comps) {
    Value v;
    v.kind = Kind::kNumber;
    v.comps = std::move(comps);
    v.is_vector = true;
    return v;
  }
  static Value Formula(NodeId id) {
    Value v;
    v.kind = Kind::kFormula;
    v.formula = id;
    return v;
  }
  std::string bool_field;  // kFormula: the name of the Boolean field this value is, if any
  bool ok() const { return kind != Kind::kError; }
  bool is_scalar() const { return kind == Kind::kNumber && !is_vector; }
};

std::string Describe(const Value& v) {
  switch (v.kind) {
    case Value::Kind::kError:
      return "an invalid value";
    case Value::Kind::kFormula:
      return "a formula";
    case Value::Kind::kNumber:
      return v.is_vector ? fmt::format("a vector of {}", v.comps.size()) : "a number";
  }
  return "a value";
}

enum class SymbolKind { kField, kConst, kLet, kPred, kFormula };

const char* SymbolKindName(SymbolKind kind) {
  switch (kind) {
    case SymbolKind::kField:
      return "state field";
    case SymbolKind::kConst:
      return "constant";
    case SymbolKind::kLet:
      return "let";
    case SymbolKind::kPred:
      return "predicate";
    case SymbolKind::kFormula:
      return "formula";
  }
  return "name";
}

struct Reference {
  std::size_t symbol;
  SourceRange range;
};

struct Symbol {
  std::string name;
  SymbolKind kind;
  SourceRange name_range;
  const Decl* decl = nullptr;        // const, let, pred, formula
  const FieldDecl* field = nullptr;  // state field
  std::size_t field_index = 0;
  std::vector<Reference> refs;
  bool done = false;
  Value value;
};

class Analyzer {
 public:
  Analyzer(const SourceFile& file, Diagnostics& diags, Model& model)
      : file_(file), diags_(diags), model_(model) {}

  bool Run(const SpecAst& ast, const std::string& default_name) {
    model_.name = default_name;
    CollectSymbols(ast);
    std::vector<std::size_t> order = SortByDependencies();
    // The time options first: formulas read them when they convert bounds in seconds.
    for (const Decl* option : options_) {
      if (IsTimeOption(*option)) AnalyzeOption(*option);
    }
    for (std::size_t s : order) {
      if (diags_.at_limit()) break;
      AnalyzeSymbol(symbols_[s]);
    }
    for (const Decl* option : options_) {
      if (!IsTimeOption(*option)) AnalyzeOption(*option);
    }
    FinishBooleans();
    for (const Symbol& s : symbols_) {
      if (s.kind != SymbolKind::kFormula || s.value.kind != Value::Kind::kFormula) continue;
      FormulaDef def;
      def.name = s.name;
      def.range = s.name_range;
      def.root = s.value.formula;
      def.text = CollapseSpace(Text(s.decl->value->range));
      model_.outputs.push_back(def);
    }
    for (const Symbol& s : symbols_) {
      if (s.kind != SymbolKind::kConst || s.value.kind != Value::Kind::kNumber) continue;
      ConstantDef def;
      def.name = s.name;
      def.range = s.name_range;
      def.is_vector = s.value.is_vector;
      for (NodeId c : s.value.comps) def.values.push_back(model_.arith.ConstValue(c));
      model_.constants.push_back(std::move(def));
    }
    return !diags_.has_errors();
  }

 private:
  std::string Text(SourceRange r) const { return file_.text().substr(r.begin, r.end - r.begin); }

  // ---- names -----------------------------------------------------------------------------

  bool CheckName(std::string_view name, SourceRange range) {
    if (IsCppKeyword(name)) {
      diags_.Error(range, fmt::format("`{}` is a C++ keyword and cannot be used as a name "
                                      "(names become C++ identifiers)",
                                      name));
      return false;
    }
    if (FindBuiltin(name)) {
      diags_.Error(range,
                   fmt::format("`{}` is a built-in function and cannot be used as a name", name));
      return false;
    }
    if (name.front() == '_' || name.find("__") != std::string_view::npos) {
      diags_.Error(range, fmt::format("`{}` is reserved: names must not start with `_` or "
                                      "contain `__`",
                                      name));
      return false;
    }
    if (name.rfind("TLTL_", 0) == 0) {
      diags_.Error(range, fmt::format("`{}` is reserved: names must not start with `TLTL_`", name));
      return false;
    }
    for (std::string_view r : kReservedNames) {
      if (name == r) {
        diags_.Error(range, fmt::format("`{}` is reserved for the generated code", name));
        return false;
      }
    }
    return true;
  }

  void AddSymbol(Symbol symbol) {
    bool valid = CheckName(symbol.name, symbol.name_range);
    auto it = by_name_.find(symbol.name);
    if (it != by_name_.end()) {
      const Symbol& prev = symbols_[it->second];
      diags_.Error(symbol.name_range, fmt::format("duplicate name `{}`", symbol.name));
      diags_.Note(prev.name_range, fmt::format("`{}` was first defined here as a {}", prev.name,
                                               SymbolKindName(prev.kind)));
      return;
    }
    // A rejected name stays defined (with no value), so its uses are not reported again.
    if (!valid) cyclic_.insert(symbols_.size());
    by_name_[symbol.name] = symbols_.size();
    symbols_.push_back(std::move(symbol));
  }

  void CollectSymbols(const SpecAst& ast) {
    const Decl* spec_decl = nullptr;
    std::map<std::string, const Decl*> seen_options;
    std::int64_t offset = 0;
    for (const Decl& d : ast.decls) {
      switch (d.kind) {
        case DeclKind::kSpec:
          if (d.name.empty()) break;
          if (spec_decl) {
            diags_.Error(d.range, "only one `spec` declaration is allowed");
            diags_.Note(spec_decl->range, "the spec was named here");
            break;
          }
          spec_decl = &d;
          if (CheckName(d.name, d.name_range)) {
            model_.name = d.name;
            model_.name_range = d.name_range;
            model_.name_declared = true;
          }
          break;
        case DeclKind::kOption: {
          if (d.name.empty() || !d.value) break;
          auto [it, inserted] = seen_options.emplace(d.name, &d);
          if (!inserted) {
            diags_.Error(d.name_range, fmt::format("option `{}` is set twice", d.name));
            diags_.Note(it->second->name_range, "first set here");
            break;
          }
          options_.push_back(&d);
          break;
        }
        case DeclKind::kState:
          for (const FieldDecl& f : d.fields) {
            if (f.name.empty()) continue;
            Field field;
            field.name = f.name;
            field.range = f.name_range;
            field.is_vector = f.size.has_value();
            field.boolean = f.boolean;
            if (f.boolean && f.size) {
              diags_.Error(f.size_range, fmt::format("a Boolean field is one flag; declare one "
                                                     "field per flag instead of `{}[{}]`",
                                                     f.name, *f.size));
            }
            if (f.boolean && f.lo) {
              diags_.Error(f.bounds_range, fmt::format("Boolean field `{}` takes no bounds "
                                                       "(its values are 0 and 1)",
                                                       f.name));
            }
            std::int64_t size = f.size.value_or(1);
            if (f.size && (size < 1 || size > kMaxFieldSize)) {
              diags_.Error(f.size_range, fmt::format("a state field has 1 to {} components, "
                                                     "not {}",
                                                     kMaxFieldSize, size));
              size = 1;
            }
            if (offset + size > kMaxStateDim) {
              diags_.Error(f.name_range,
                           fmt::format("the state has more than {} components", kMaxStateDim));
              size = 1;
            }
            field.offset = static_cast<std::uint32_t>(offset);
            field.size = static_cast<std::uint32_t>(size);
            offset += size;
            Symbol s;
            s.name = f.name;
            s.kind = SymbolKind::kField;
            s.name_range = f.name_range;
            s.field = &f;
            s.field_index = model_.fields.size();
            model_.fields.push_back(field);
            AddSymbol(std::move(s));
          }
          break;
        case DeclKind::kConst:
        case DeclKind::kLet:
        case DeclKind::kPred:
        case DeclKind::kFormula: {
          if (d.name.empty() || !d.value) break;
          Symbol s;
          s.name = d.name;
          s.kind = d.kind == DeclKind::kConst  ? SymbolKind::kConst
                   : d.kind == DeclKind::kLet  ? SymbolKind::kLet
                   : d.kind == DeclKind::kPred ? SymbolKind::kPred
                                               : SymbolKind::kFormula;
          s.name_range = d.name_range;
          s.decl = &d;
          AddSymbol(std::move(s));
          break;
        }
      }
    }
    model_.state_dim = static_cast<std::uint32_t>(offset);
    for (Symbol& s : symbols_) {
      if (s.decl) CollectRefs(*s.decl->value, s.refs);
      if (s.field && s.field->lo) CollectRefs(*s.field->lo, s.refs);
      if (s.field && s.field->hi) CollectRefs(*s.field->hi, s.refs);
    }
  }

  void CollectRefs(const Expr& e, std::vector<Reference>& refs) {
    if (e.kind == ExprKind::kName) {
      auto it = by_name_.find(e.name);
      if (it != by_name_.end()) refs.push_back({it->second, e.range});
    }
    for (const ExprPtr& a : e.args) CollectRefs(*a, refs);
  }

  // Orders symbols so that each comes after everything it refers to; reports cycles.
  std::vector<std::size_t> SortByDependencies() {
    enum Color { kWhite, kGray, kBlack };
    std::vector<Color> color(symbols_.size(), kWhite);
    std::vector<std::size_t> order;
    struct Frame {
      std::size_t symbol;
      std::size_t next_ref;
    };
    for (std::size_t root = 0; root < symbols_.size(); ++root) {
      if (color[root] != kWhite) continue;
      std::vector<Frame> stack = {{root, 0}};
      color[root] = kGray;
      while (!stack.empty()) {
        Frame& top = stack.back();
        Symbol& sym = symbols_[top.symbol];
        if (top.next_ref == sym.refs.size()) {
          color[top.symbol] = kBlack;
          order.push_back(top.symbol);
          stack.pop_back();
          continue;
        }
        const Reference& ref = sym.refs[top.next_ref++];
        if (color[ref.symbol] == kWhite) {
          color[ref.symbol] = kGray;
          stack.push_back({ref.symbol, 0});
        } else if (color[ref.symbol] == kGray) {
          ReportCycle(stack, ref);
        }
      }
    }
    return order;
  }

  template <typename Stack>
  void ReportCycle(const Stack& stack, const Reference& ref) {
    std::string path;
    bool in_cycle = false;
    for (const auto& frame : stack) {
      if (frame.symbol == ref.symbol) in_cycle = true;
      if (!in_cycle) continue;
      path += symbols_[frame.symbol].name + " -> ";
      cyclic_.insert(frame.symbol);
    }
    path += symbols_[ref.symbol].name;
    const Symbol& target = symbols_[ref.symbol];
    diags_.Error(ref.range, fmt::format("recursive definition: `{}` is defined in terms of "
                                        "itself ({})",
                                        target.name, path));
  }

  // ---- declarations ----------------------------------------------------------------------

  void AnalyzeSymbol(Symbol& s) {
    s.done = true;
    if (cyclic_.count(static_cast<std::size_t>(&s - symbols_.data()))) return;
    if (s.kind == SymbolKind::kField) {
      AnalyzeField(s);
      return;
    }
    const Expr& e = *s.decl->value;
    Value v = Eval(e);
    if (!v.ok()) return;
    switch (s.kind) {
      case SymbolKind::kConst:
        if (v.kind != Value::Kind::kNumber) {
          diags_.Error(e.range, fmt::format("constant `{}` must be a number or a vector, not {}",
                                            s.name, Describe(v)));
          return;
        }
        for (NodeId c : v.comps) {
          if (!model_.arith.IsConst(c)) {
            diags_.Error(e.range, fmt::format("constant `{}` depends on the state; use `let` "
                                              "for expressions over the state",
                                              s.name));
            return;
          }
        }
        break;
      case SymbolKind::kLet:
        if (v.kind != Value::Kind::kNumber) {
          diags_.Error(e.range, fmt::format("`let {}` must be arithmetic, not {}; name "
                                            "conditions with `pred` or `formula`",
                                            s.name, Describe(v)));
          return;
        }
        break;
      case SymbolKind::kPred:
        if (!ExpectFormula(v, e, fmt::format("predicate `{}`", s.name))) return;
        if (model_.formulas.node(v.formula).temporal) {
          diags_.Error(e.range, fmt::format("predicate `{}` uses temporal operators (X, WX, F, "
                                            "G, U, T); declare it with `formula` instead",
                                            s.name));
          return;
        }
        break;
      case SymbolKind::kFormula:
        if (!ExpectFormula(v, e, fmt::format("formula `{}`", s.name))) return;
        break;
      case SymbolKind::kField:
        break;
    }
    s.value = std::move(v);
  }

  void AnalyzeField(Symbol& s) {
    Field& field = model_.fields[s.field_index];
    if (field.boolean) {
      AnalyzeBooleanField(s, field);
      return;
    }
    std::vector<NodeId> comps;
    for (std::uint32_t i = 0; i < field.size; ++i) {
      comps.push_back(model_.arith.State(field.offset + i));
    }
    s.value = field.is_vector ? Value::Vector(std::move(comps)) : Value::Scalar(comps[0]);
    const FieldDecl& f = *s.field;
    if (!f.lo || !f.hi) return;
    std::optional<double> lo = ConstScalar(*f.lo, "a bound of a state field");
    std::optional<double> hi = ConstScalar(*f.hi, "a bound of a state field");
    if (!lo || !hi) return;
    if (*lo > *hi) {
      diags_.Error(f.bounds_range, fmt::format("bad bounds for `{}`: the lower bound {} is "
                                               "greater than the upper bound {}",
                                               f.name, *lo, *hi));
      return;
    }
    field.has_bounds = true;
    field.lo = *lo;
    field.hi = *hi;
  }

  // A Boolean field is an atom of its own: `gripper_closed` is true where the value is 1.
  // Its margin needs rho_max, which the options set after the declarations: FinishBooleans
  // sets it; until then it is the state component.
  void AnalyzeBooleanField(Symbol& s, const Field& field) {
    if (field.is_vector || s.field->lo) return;  // reported
    Atom atom;
    atom.margin = model_.arith.State(field.offset);
    atom.boolean = true;
    atom.component = field.offset;
    atom.range = field.range;
    atom.text = field.name;
    FormulaNode node;
    node.op = FormulaOp::kAtom;
    node.a = static_cast<NodeId>(model_.atoms.size());
    model_.atoms.push_back(std::move(atom));
    s.value = Value::Formula(model_.formulas.Add(node));
    s.value.bool_field = field.name;
  }

  void FinishBooleans() {
    for (Atom& atom : model_.atoms) {
      if (!atom.boolean) continue;
      atom.margin = model_.arith.Apply(ScalarOp::kTruth, model_.arith.State(atom.component),
                                       model_.arith.Const(model_.rho_max));
    }
  }

  // The error for a Boolean field used as a number, at `e`.
  void BooleanAsNumber(const Value& v, const Expr& e, std::string_view what) {
    diags_.Error(e.range, fmt::format("`{0}` is a Boolean field, so it cannot be {1}; use it as a "
                                      "condition: `{0}` or `!{0}`",
                                      v.bool_field, what));
  }

  // Evaluates `e`, which must be a finite constant scalar.
  std::optional<double> ConstScalar(const Expr& e, std::string_view what) {
    Value v = Eval(e);
    if (!v.ok()) return std::nullopt;
    if (!v.is_scalar() || !model_.arith.IsConst(v.comps[0])) {
      diags_.Error(e.range,
                   fmt::format("{} must be a constant number, not {}", what,
                               v.is_scalar() ? "an expression over the state" : Describe(v)));
      return std::nullopt;
    }
    return model_.arith.ConstValue(v.comps[0]);
  }

  static bool IsTimeOption(const Decl& d) { return d.name == "dt" || d.name == "round_bounds"; }

  static bool HasName(const Expr& e) {
    if (e.kind == ExprKind::kName) return true;
    for (const ExprPtr& a : e.args) {
      if (HasName(*a)) return true;
    }
    return false;
  }

  void AnalyzeOption(const Decl& d) {
    const Expr& e = *d.value;
    if (d.name == "dt") {
      // Read before the declarations are, so it may not use their names.
      if (HasName(e)) {
        diags_.Error(e.range, "`dt` must be a number (seconds per step), written without names");
        return;
      }
      std::optional<double> v = ConstScalar(e, "`dt`");
      if (!v) return;
      if (!(*v > 0)) {
        diags_.Error(e.range, fmt::format("`dt` must be greater than zero, not {}", *v));
        return;
      }
      dt_ = *v;
      dt_text_ = CollapseSpace(Text(e.range));
    } else if (d.name == "round_bounds") {
      bool nearest = e.kind == ExprKind::kName && e.name == "nearest";
      bool exact = e.kind == ExprKind::kName && e.name == "exact";
      if (!nearest && !exact) {
        diags_.Error(e.range, "`round_bounds` is `exact` (the default) or `nearest`");
        return;
      }
      round_nearest_ = nearest;
    } else if (d.name == "rho_max") {
      std::optional<double> v = ConstScalar(e, "`rho_max`");
      if (!v) return;
      if (!(*v > 0)) {
        diags_.Error(e.range, fmt::format("`rho_max` must be greater than zero, not {}", *v));
        return;
      }
      model_.rho_max = *v;
    } else if (d.name == "normalize") {
      bool on = e.kind == ExprKind::kTrue || (e.kind == ExprKind::kName && e.name == "on");
      bool off = e.kind == ExprKind::kFalse || (e.kind == ExprKind::kName && e.name == "off");
      if (!on && !off) {
        diags_.Error(e.range, "`normalize` is `on` or `off`");
        return;
      }
      model_.normalize = on;
    } else {
      diags_.Error(d.name_range, fmt::format("unknown option `{}` (options: `rho_max`, "
                                             "`normalize`, `dt`, `round_bounds`)",
                                             d.name));
    }
  }

  // ---- expressions -----------------------------------------------------------------------

  bool ExpectFormula(const Value& v, const Expr& e, std::string_view what) {
    if (v.kind == Value::Kind::kFormula) return true;
    if (v.ok()) {
      diags_.Error(e.range, fmt::format("{} must be a formula, but this is {}{}", what, Describe(v),
                                        v.is_scalar() ? " (compare it, e.g. `x > 0`)" : ""));
    }
    return false;
  }

  bool ExpectNumber(const Value& v, const Expr& e, std::string_view what) {
    if (v.kind == Value::Kind::kNumber) return true;
    if (!v.bool_field.empty()) {
      BooleanAsNumber(v, e, fmt::format("{} (a number)", what));
      return false;
    }
    if (v.ok()) {
      diags_.Error(e.range, fmt::format("{} must be a number, but this is {}", what, Describe(v)));
    }
    return false;
  }

  // Fails (returning an error Value) once the spec expands to too many scalar operations.
  bool TooLarge(const Expr& e, std::size_t more = 0) {
    if (!reported_size_ && model_.arith.nodes().size() + more <= kMaxScalarNodes) return false;
    if (!reported_size_) {
      reported_size_ = true;
      diags_.Error(e.range, fmt::format("the spec expands to more than {} scalar operations",
                                        kMaxScalarNodes));
    }
    return true;
  }

  // A result whose constant components are not finite is an error at `e`.
  Value CheckFinite(Value v, const Expr& e) {
    if (v.kind != Value::Kind::kNumber) return v;
    for (NodeId c : v.comps) {
      if (model_.arith.IsConst(c) && !std::isfinite(model_.arith.ConstValue(c))) {
        double value = model_.arith.ConstValue(c);
        diags_.Error(e.range, std::isnan(value)
                                  ? std::string("this constant expression is not a number (NaN)")
                                  : fmt::format("this constant expression is infinite ({})",
                                                value > 0 ? "inf" : "-inf"));
        return Value::Error();
      }
    }
    if (TooLarge(e)) return Value::Error();
    return v;
  }

  // Applies a binary op element-wise, broadcasting scalars.
  Value Elementwise(ScalarOp op, const Value& a, const Value& b, const Expr& e,
                    std::string_view what) {
    std::size_t n = std::max(a.comps.size(), b.comps.size());
    if (a.is_vector && b.is_vector && a.comps.size() != b.comps.size()) {
      diags_.Error(e.range,
                   fmt::format("size mismatch in {}: {} and {}", what, Describe(a), Describe(b)));
      return Value::Error();
    }
    if (TooLarge(e, n)) return Value::Error();  // check before expanding, not after
    std::vector<NodeId> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      NodeId x = a.comps[a.is_vector ? i : 0];
      NodeId y = b.comps[b.is_vector ? i : 0];
      out.push_back(model_.arith.Apply(op, x, y));
    }
    if (a.is_vector || b.is_vector) return CheckFinite(Value::Vector(std::move(out)), e);
    return CheckFinite(Value::Scalar(out[0]), e);
  }

  Value Map(ScalarOp op, const Value& a, const Expr& e) {
    if (TooLarge(e, a.comps.size())) return Value::Error();
    std::vector<NodeId> out;
    out.reserve(a.comps.size());
    for (NodeId x : a.comps) out.push_back(model_.arith.Apply(op, x));
    Value v = a;
    v.comps = std::move(out);
    return CheckFinite(std::move(v), e);
  }

  NodeId SumOfSquares(const std::vector<NodeId>& comps) {
    NodeId sum = model_.arith.Apply(ScalarOp::kSquare, comps[0]);
    for (std::size_t i = 1; i < comps.size(); ++i) {
      sum =
          model_.arith.Apply(ScalarOp::kAdd, sum, model_.arith.Apply(ScalarOp::kSquare, comps[i]));
    }
    return sum;
  }

  Value Formula(FormulaNode node, const Expr& e) {
    NodeId id = model_.formulas.Add(node);
    if (model_.formulas.node(id).depth > FormulaGraph::kMaxDepth) {
      if (!reported_depth_) {
        reported_depth_ = true;
        diags_.Error(e.range, fmt::format("formula is nested too deeply (more than {} levels)",
                                          FormulaGraph::kMaxDepth));
      }
      return Value::Error();
    }
    return Value::Formula(id);
  }

  Value Eval(const Expr& e) {
    switch (e.kind) {
      case ExprKind::kError:
        return Value::Error();
      case ExprKind::kNumber:
        return Value::Scalar(model_.arith.Const(e.number));
      case ExprKind::kTrue:
        return Formula({FormulaOp::kTrue}, e);
      case ExprKind::kFalse:
        return Formula({FormulaOp::kFalse}, e);
      case ExprKind::kName:
        return EvalName(e);
      case ExprKind::kVector:
        return EvalVector(e);
      case ExprKind::kIndex:
        return EvalIndex(e);
      case ExprKind::kCall:
        return EvalCall(e);
      case ExprKind::kNeg: {
        Value a = Eval(*e.args[0]);
        if (!ExpectNumber(a, *e.args[0], "the operand of unary `-`")) return Value::Error();
        return Map(ScalarOp::kNeg, a, e);
      }
      case ExprKind::kAdd:
      case ExprKind::kSub:
      case ExprKind::kMul:
      case ExprKind::kDiv:
        return EvalArith(e);
      case ExprKind::kCompare:
        return EvalCompare(e);
      case ExprKind::kNot:
      case ExprKind::kNext:
      case ExprKind::kWeakNext:
      case ExprKind::kEventually:
      case ExprKind::kAlways:
      case ExprKind::kPrevious:
      case ExprKind::kWeakPrevious:
      case ExprKind::kOnce:
      case ExprKind::kHistorically:
      case ExprKind::kRise:
      case ExprKind::kFall:
        return EvalUnaryFormula(e);
      case ExprKind::kAnd:
      case ExprKind::kOr:
      case ExprKind::kImplies:
      case ExprKind::kIff:
      case ExprKind::kXor:
      case ExprKind::kUntil:
      case ExprKind::kThen:
      case ExprKind::kSince:
        return EvalBinaryFormula(e);
    }
    return Value::Error();
  }

  Value EvalName(const Expr& e) {
    auto it = by_name_.find(e.name);
    if (it == by_name_.end()) {
      std::string hint;
      std::size_t best = 3;
      for (const Symbol& s : symbols_) {
        if (e.name.size() > 64 || s.name.size() > 64) continue;
        std::size_t d = EditDistance(e.name, s.name);
        if (d < best && d * 4 <= std::max(e.name.size(), s.name.size())) {
          best = d;
          hint = fmt::format("; did you mean `{}`?", s.name);
        }
      }
      if (e.name == "on" || e.name == "off") hint = "; `on` and `off` are values of options";
      if (FindBuiltin(e.name)) hint = fmt::format("; `{}` is a function, call it", e.name);
      diags_.Error(e.range, fmt::format("unknown name `{}`{}", e.name, hint));
      return Value::Error();
    }
    const Symbol& s = symbols_[it->second];
    return s.value;  // an error value when its definition failed (already reported)
  }

  Value EvalVector(const Expr& e) {
    std::vector<NodeId> comps;
    bool ok = true;
    for (const ExprPtr& a : e.args) {
      Value v = Eval(*a);
      if (!v.ok()) {
        ok = false;
        continue;
      }
      if (!v.is_scalar()) {
        diags_.Error(a->range,
                     fmt::format("vector elements must be numbers, but this is {}", Describe(v)));
        ok = false;
        continue;
      }
      comps.push_back(v.comps[0]);
    }
    if (!ok) return Value::Error();
    return Value::Vector(std::move(comps));
  }

  Value EvalIndex(const Expr& e) {
    Value base = Eval(*e.args[0]);
    Value index = Eval(*e.args[1]);
    if (!base.ok() || !index.ok()) return Value::Error();
    if (base.kind != Value::Kind::kNumber || !base.is_vector) {
      diags_.Error(e.args[0]->range,
                   fmt::format("only vectors can be indexed, but this is {}", Describe(base)));
      return Value::Error();
    }
    const Expr& ie = *e.args[1];
    if (!index.is_scalar() || !model_.arith.IsConst(index.comps[0])) {
      diags_.Error(ie.range, "an index must be a constant whole number");
      return Value::Error();
    }
    double i = model_.arith.ConstValue(index.comps[0]);
    if (i != std::floor(i)) {
      diags_.Error(ie.range, fmt::format("an index must be a whole number, not {}", i));
      return Value::Error();
    }
    if (i < 0 || i >= static_cast<double>(base.comps.size())) {
      diags_.Error(ie.range, fmt::format("index {} is out of range for {} (valid: 0 to {})", i,
                                         Describe(base), base.comps.size() - 1));
      return Value::Error();
    }
    return Value::Scalar(base.comps[static_cast<std::size_t>(i)]);
  }

  Value EvalArith(const Expr& e) {
    static const std::map<ExprKind, std::pair<ScalarOp, const char*>> kOps = {
        {ExprKind::kAdd, {ScalarOp::kAdd, "`+`"}},
        {ExprKind::kSub, {ScalarOp::kSub, "`-`"}},
        {ExprKind::kMul, {ScalarOp::kMul, "`*`"}},
        {ExprKind::kDiv, {ScalarOp::kDiv, "`/`"}},
    };
    auto [op, name] = kOps.at(e.kind);
    Value a = Eval(*e.args[0]);
    Value b = Eval(*e.args[1]);
    bool ok = ExpectNumber(a, *e.args[0], fmt::format("the left operand of {}", name));
    ok = ExpectNumber(b, *e.args[1], fmt::format("the right operand of {}", name)) && ok;
    if (!ok) return Value::Error();
    return Elementwise(op, a, b, e, name);
  }

  Value EvalCall(const Expr& e) {
    const BuiltinInfo* fn = FindBuiltin(e.name);
    if (!fn) {
      auto it = by_name_.find(e.name);
      if (it != by_name_.end()) {
        diags_.Error(e.name_range, fmt::format("`{}` is a {}, not a function", e.name,
                                               SymbolKindName(symbols_[it->second].kind)));
      } else {
        diags_.Error(e.name_range, fmt::format("unknown function `{}` (functions: abs sqrt exp "
                                               "log sin cos tan atan2 min max pow norm dist dot)",
                                               e.name));
      }
      return Value::Error();
    }
    std::vector<Value> args;
    bool ok = true;
    for (std::size_t i = 0; i < e.args.size(); ++i) {
      Value v = Eval(*e.args[i]);
      ok = ExpectNumber(v, *e.args[i], fmt::format("argument {} of `{}`", i + 1, e.name)) && ok;
      args.push_back(std::move(v));
    }
    if (!ok) return Value::Error();
    auto arity = [&](std::size_t n) {
      if (args.size() == n) return true;
      diags_.Error(e.range, fmt::format("`{}` takes {} argument{}, not {}", e.name, n,
                                        n == 1 ? "" : "s", args.size()));
      return false;
    };
    switch (fn->id) {
      case Builtin::kAbs:
      case Builtin::kSqrt:
      case Builtin::kExp:
      case Builtin::kLog:
      case Builtin::kSin:
      case Builtin::kCos:
      case Builtin::kTan:
        if (!arity(1)) return Value::Error();
        return Map(fn->op, args[0], e);
      case Builtin::kAtan2:
      case Builtin::kPow:
        if (!arity(2)) return Value::Error();
        return Elementwise(fn->op, args[0], args[1], e, fmt::format("`{}`", e.name));
      case Builtin::kMin:
      case Builtin::kMax: {
        if (args.empty()) {
          diags_.Error(e.range, fmt::format("`{}` needs at least one argument", e.name));
          return Value::Error();
        }
        if (args.size() == 1) {
          if (!args[0].is_vector) {
            diags_.Error(e.range, fmt::format("`{}` of one argument takes a vector (its "
                                              "smallest or largest component)",
                                              e.name));
            return Value::Error();
          }
          NodeId acc = args[0].comps[0];
          for (std::size_t i = 1; i < args[0].comps.size(); ++i) {
            acc = model_.arith.Apply(fn->op, acc, args[0].comps[i]);
          }
          return CheckFinite(Value::Scalar(acc), e);
        }
        Value acc = args[0];
        for (std::size_t i = 1; i < args.size(); ++i) {
          acc = Elementwise(fn->op, acc, args[i], e, fmt::format("`{}`", e.name));
          if (!acc.ok()) return acc;
        }
        return acc;
      }
      case Builtin::kNorm:
        if (!arity(1)) return Value::Error();
        if (!args[0].is_vector) return Map(ScalarOp::kAbs, args[0], e);
        return CheckFinite(
            Value::Scalar(model_.arith.Apply(ScalarOp::kSqrt, SumOfSquares(args[0].comps))), e);
      case Builtin::kDist: {
        if (!arity(2)) return Value::Error();
        Value diff = Elementwise(ScalarOp::kSub, args[0], args[1], e, "`dist`");
        if (!diff.ok()) return diff;
        if (!diff.is_vector) return Map(ScalarOp::kAbs, diff, e);
        return CheckFinite(
            Value::Scalar(model_.arith.Apply(ScalarOp::kSqrt, SumOfSquares(diff.comps))), e);
      }
      case Builtin::kDot: {
        if (!arity(2)) return Value::Error();
        Value prod = Elementwise(ScalarOp::kMul, args[0], args[1], e, "`dot`");
        if (!prod.ok()) return prod;
        NodeId sum = prod.comps[0];
        for (std::size_t i = 1; i < prod.comps.size(); ++i) {
          sum = model_.arith.Apply(ScalarOp::kAdd, sum, prod.comps[i]);
        }
        return CheckFinite(Value::Scalar(sum), e);
      }
      case Builtin::kNone:
        break;
    }
    return Value::Error();
  }

  NodeId InternAtom(NodeId margin, const Expr& e, SourceRange range) {
    double scale = e.scale.value_or(0);
    auto key = std::make_pair(margin, e.scale ? scale : -1.0);
    auto it = atom_index_.find(key);
    if (it != atom_index_.end()) return it->second;
    Atom atom;
    atom.margin = margin;
    atom.explicit_scale = e.scale.has_value();
    atom.scale = e.scale.value_or(1);
    atom.range = range;
    atom.text = Text(range);
    if (e.scale) atom.text += fmt::format(" scale {}", Text(e.scale_range));
    NodeId index = static_cast<NodeId>(model_.atoms.size());
    model_.atoms.push_back(std::move(atom));
    atom_index_.emplace(key, index);
    return index;
  }

  // comparison: a conjunction of atoms, one per adjacent pair.
  Value EvalCompare(const Expr& e) {
    std::vector<Value> sides;
    bool ok = true;
    for (std::size_t i = 0; i < e.args.size(); ++i) {
      Value v = Eval(*e.args[i]);
      if (!v.bool_field.empty()) {
        BooleanAsNumber(v, *e.args[i], "compared with a number");
        v = Value::Error();
      } else if (v.ok() && !v.is_scalar()) {
        diags_.Error(
            e.args[i]->range,
            fmt::format("a comparison needs numbers on both sides, but this is {}{}", Describe(v),
                        v.is_vector ? " (index it, or use norm or dist)" : ""));
        v = Value::Error();
      }
      ok = ok && v.ok();
      sides.push_back(std::move(v));
    }
    if (!ok || (e.scale && !(*e.scale > 0))) return Value::Error();
    std::optional<NodeId> conj;
    for (std::size_t i = 0; i < e.compare_ops.size(); ++i) {
      NodeId l = sides[i].comps[0], r = sides[i + 1].comps[0];
      Tok op = e.compare_ops[i];
      bool less = op == Tok::kLess || op == Tok::kLessEq;
      NodeId margin = model_.arith.Apply(ScalarOp::kSub, less ? r : l, less ? l : r);
      SourceRange range{e.args[i]->range.begin, e.args[i + 1]->range.end};
      FormulaNode atom;
      atom.op = FormulaOp::kAtom;
      atom.a = InternAtom(margin, e, range);
      Value a = Formula(atom, e);
      if (!a.ok()) return a;
      if (!conj) {
        conj = a.formula;
      } else {
        FormulaNode both;
        both.op = FormulaOp::kAnd;
        both.a = *conj;
        both.b = a.formula;
        Value c = Formula(both, e);
        if (!c.ok()) return c;
        conj = c.formula;
      }
    }
    if (TooLarge(e)) return Value::Error();
    return Value::Formula(*conj);
  }

  static const char* FormulaOpSpelling(ExprKind kind) {
    switch (kind) {
      case ExprKind::kNot:
        return "`!`";
      case ExprKind::kNext:
        return "`X`";
      case ExprKind::kWeakNext:
        return "`WX`";
      case ExprKind::kEventually:
        return "`F`";
      case ExprKind::kAlways:
        return "`G`";
      case ExprKind::kAnd:
        return "`&&`";
      case ExprKind::kOr:
        return "`||`";
      case ExprKind::kImplies:
        return "`->`";
      case ExprKind::kIff:
        return "`<->`";
      case ExprKind::kXor:
        return "`xor`";
      case ExprKind::kUntil:
        return "`U`";
      case ExprKind::kThen:
        return "`T`";
      case ExprKind::kPrevious:
        return "`Y`";
      case ExprKind::kWeakPrevious:
        return "`Z`";
      case ExprKind::kOnce:
        return "`O`";
      case ExprKind::kHistorically:
        return "`H`";
      case ExprKind::kSince:
        return "`S`";
      case ExprKind::kRise:
        return "`rise`";
      case ExprKind::kFall:
        return "`fall`";
      default:
        return "the operator";
    }
  }

  // A bound in seconds as a whole number of steps of `option dt` (nullopt after an error).
  std::optional<std::int64_t> SecondsToSteps(double seconds, SourceRange range) {
    std::string text = Text(range);
    if (!dt_) {
      diags_.Error(range, fmt::format("time bound `{}` is in seconds, but the spec sets no "
                                      "`option dt` (seconds per step)",
                                      text));
      return std::nullopt;
    }
    double steps = seconds / *dt_;
    double whole = std::round(steps);
    if (!(whole <= kMaxBoundSteps)) {
      diags_.Error(range, fmt::format("time bound `{}` is {} steps at `dt = {}`, too large "
                                      "(at most 1000000000 steps)",
                                      text, steps, dt_text_));
      return std::nullopt;
    }
    if (!round_nearest_ && std::fabs(steps - whole) > kStepTolerance * std::max(1.0, whole)) {
      diags_.Error(range, fmt::format("time bound `{}` is {} steps at `dt = {}`, not a whole "
                                      "number of steps; write a multiple of `dt`, or set "
                                      "`option round_bounds = nearest`",
                                      text, steps, dt_text_));
      return std::nullopt;
    }
    return static_cast<std::int64_t>(whole);
  }

  // The bounds of `e` in steps, in `node`; false after an error (reported here or by the
  // parser).
  bool SetBounds(FormulaNode& node, const Expr& e) {
    if (!e.bounds) return true;
    const TimeBounds& b = *e.bounds;
    std::int64_t steps[2] = {b.lo, b.hi};
    bool ok = true;
    for (int i = 0; i < 2; ++i) {
      if (!b.in_seconds[i]) continue;
      std::optional<std::int64_t> k = SecondsToSteps(b.seconds[i], b.bound_range[i]);
      ok = ok && k.has_value();
      if (k) steps[i] = *k;
    }
    if (!ok) return false;
    if (steps[0] > steps[1]) {
      if (b.in_seconds[0] || b.in_seconds[1]) {
        diags_.Error(b.range, fmt::format("bad time bounds: the lower bound `{}` ({} steps) is "
                                          "greater than the upper bound `{}` ({} steps)",
                                          Text(b.bound_range[0]), steps[0], Text(b.bound_range[1]),
                                          steps[1]));
      }
      return false;  // in steps, the parser reported it
    }
    node.bounded = true;
    node.lo = steps[0];
    node.hi = steps[1];
    return true;
  }

  Value EvalUnaryFormula(const Expr& e) {
    Value a = Eval(*e.args[0]);
    if (!ExpectFormula(a, *e.args[0],
                       fmt::format("the operand of {}", FormulaOpSpelling(e.kind)))) {
      return Value::Error();
    }
    if (e.kind == ExprKind::kWeakNext) return Weak(FormulaOp::kNext, a.formula, e);
    if (e.kind == ExprKind::kWeakPrevious) return Weak(FormulaOp::kPrevious, a.formula, e);
    if (e.kind == ExprKind::kRise || e.kind == ExprKind::kFall) {
      return Edge(a.formula, e.kind == ExprKind::kRise, e);
    }
    FormulaNode node;
    node.op = e.kind == ExprKind::kNot          ? FormulaOp::kNot
              : e.kind == ExprKind::kNext       ? FormulaOp::kNext
              : e.kind == ExprKind::kEventually ? FormulaOp::kEventually
              : e.kind == ExprKind::kAlways     ? FormulaOp::kAlways
              : e.kind == ExprKind::kPrevious   ? FormulaOp::kPrevious
              : e.kind == ExprKind::kOnce       ? FormulaOp::kOnce
                                                : FormulaOp::kHistorically;
    node.a = a.formula;
    if (!SetBounds(node, e)) return Value::Error();
    return Formula(node, e);
  }

  Value EvalBinaryFormula(const Expr& e) {
    Value a = Eval(*e.args[0]);
    Value b = Eval(*e.args[1]);
    const char* op = FormulaOpSpelling(e.kind);
    bool ok = ExpectFormula(a, *e.args[0], fmt::format("the left operand of {}", op));
    ok = ExpectFormula(b, *e.args[1], fmt::format("the right operand of {}", op)) && ok;
    if (!ok) return Value::Error();
    if (e.kind == ExprKind::kIff || e.kind == ExprKind::kXor) {
      return Iff(a.formula, b.formula, e.kind == ExprKind::kXor, e);
    }
    FormulaNode node;
    node.op = e.kind == ExprKind::kAnd       ? FormulaOp::kAnd
              : e.kind == ExprKind::kOr      ? FormulaOp::kOr
              : e.kind == ExprKind::kImplies ? FormulaOp::kImplies
              : e.kind == ExprKind::kUntil   ? FormulaOp::kUntil
              : e.kind == ExprKind::kSince   ? FormulaOp::kSince
                                             : FormulaOp::kThen;
    node.a = a.formula;
    node.b = b.formula;
    if (!SetBounds(node, e)) return Value::Error();
    return Formula(node, e);
  }

  // The derived operators are defined by the core ones (docs/language.md), and built from
  // them here, so that every kernel kind and the interpreter share one definition:
  // `WX p` is `!X !p`, `Z p` is `!Y !p`, `p <-> q` is `(p -> q) && (q -> p)`, `p xor q` is
  // `!(p <-> q)`, `rise p` is `p && !Y p` and `fall p` is `!p && !Y !p` (`!p && Z p`).
  Value Unary(FormulaOp op, NodeId a, const Expr& e) {
    FormulaNode node;
    node.op = op;
    node.a = a;
    return Formula(node, e);
  }

  Value Binary(FormulaOp op, NodeId a, NodeId b, const Expr& e) {
    FormulaNode node;
    node.op = op;
    node.a = a;
    node.b = b;
    return Formula(node, e);
  }

  // `!X !p` or `!Y !p`: the weak form of the strong `op`.
  Value Weak(FormulaOp op, NodeId a, const Expr& e) {
    Value not_a = Unary(FormulaOp::kNot, a, e);
    if (!not_a.ok()) return not_a;
    Value strong = Unary(op, not_a.formula, e);
    if (!strong.ok()) return strong;
    return Unary(FormulaOp::kNot, strong.formula, e);
  }

  // `rise p` is `p && !Y p`; `fall p` is `!p && Z p`.
  Value Edge(NodeId a, bool rise, const Expr& e) {
    Value now = rise ? Value::Formula(a) : Unary(FormulaOp::kNot, a, e);
    if (!now.ok()) return now;
    Value before = Value::Error();
    if (rise) {
      Value previous = Unary(FormulaOp::kPrevious, a, e);
      if (!previous.ok()) return previous;
      before = Unary(FormulaOp::kNot, previous.formula, e);
    } else {
      before = Weak(FormulaOp::kPrevious, a, e);
    }
    if (!before.ok()) return before;
    return Binary(FormulaOp::kAnd, now.formula, before.formula, e);
  }

  Value Iff(NodeId a, NodeId b, bool exclusive, const Expr& e) {
    Value ab = Binary(FormulaOp::kImplies, a, b, e);
    if (!ab.ok()) return ab;
    Value ba = Binary(FormulaOp::kImplies, b, a, e);
    if (!ba.ok()) return ba;
    Value both = Binary(FormulaOp::kAnd, ab.formula, ba.formula, e);
    if (!both.ok() || !exclusive) return both;
    return Unary(FormulaOp::kNot, both.formula, e);
  }

  const SourceFile& file_;
  Diagnostics& diags_;
  Model& model_;
  std::vector<Symbol> symbols_;
  std::map<std::string, std::size_t> by_name_;
  std::set<std::size_t> cyclic_;
  std::vector<const Decl*> options_;
  std::map<std::pair<NodeId, double>, NodeId> atom_index_;
  bool reported_size_ = false;
  bool reported_depth_ = false;
  std::optional<double> dt_;    // `option dt`, seconds per step
  std::string dt_text_;         // as written, for messages
  bool round_nearest_ = false;  // `option round_bounds = nearest`
};

}  // namespace

bool Analyze(const SourceFile& file, const SpecAst& ast, const std::string& default_name,
             Diagnostics& diags, Model& model) {
  return Analyzer(file, diags, model).Run(ast, default_name);
}

}  // namespace tltl
