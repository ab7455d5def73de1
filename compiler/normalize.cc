// Normalization of atom scales by interval arithmetic over the declared bounds.
#include "normalize.h"

#include <cmath>

#include <fmt/format.h>

namespace tltl {

std::vector<Interval> ScalarIntervals(const Model& model) {
  std::vector<Interval> box(model.state_dim);
  for (const Field& f : model.fields) {
    if (!f.has_bounds) continue;
    for (std::uint32_t i = 0; i < f.size; ++i) box[f.offset + i] = {f.lo, f.hi};
  }
  const auto& nodes = model.arith.nodes();
  std::vector<Interval> iv(nodes.size());
  for (std::size_t id = 0; id < nodes.size(); ++id) {
    const ScalarNode& n = nodes[id];
    Interval a = Arity(n.op) > 0 ? iv[n.a] : Interval{};
    Interval b = Arity(n.op) > 1 ? iv[n.b] : Interval{};
    Interval r;
    switch (n.op) {
      case ScalarOp::kConst:
        r = Interval::Point(n.value);
        break;
      case ScalarOp::kState:
        r = box[n.index];
        break;
      case ScalarOp::kNeg:
        r = -a;
        break;
      case ScalarOp::kAdd:
        r = a + b;
        break;
      case ScalarOp::kSub:
        r = a - b;
        break;
      case ScalarOp::kMul:
        r = a * b;
        break;
      case ScalarOp::kDiv:
        r = a / b;
        break;
      case ScalarOp::kSquare:
        r = Square(a);
        break;
      case ScalarOp::kAbs:
        r = Abs(a);
        break;
      case ScalarOp::kSqrt:
        r = Sqrt(a);
        break;
      case ScalarOp::kExp:
        r = Exp(a);
        break;
      case ScalarOp::kLog:
        r = Log(a);
        break;
      case ScalarOp::kSin:
        r = Sin(a);
        break;
      case ScalarOp::kCos:
        r = Cos(a);
        break;
      case ScalarOp::kTan:
        r = Tan(a);
        break;
      case ScalarOp::kAtan2:
        r = Atan2(a, b);
        break;
      case ScalarOp::kMin:
        r = Min(a, b);
        break;
      case ScalarOp::kMax:
        r = Max(a, b);
        break;
      case ScalarOp::kPow:
        r = Pow(a, b);
        break;
      case ScalarOp::kTruth:
        r = {-b.hi, b.hi};
        break;
    }
    if (std::isnan(r.lo) || std::isnan(r.hi)) r = Interval::Whole();
    iv[id] = r;
  }
  return iv;
}

namespace {

// For each scalar node: whether it reads the state, and the first field it reads that has
// no bounds (-1 if none).
struct Reads {
  bool state = false;
  int unbounded_field = -1;
};

std::vector<Reads> ScalarReads(const Model& model) {
  std::vector<int> field_of(model.state_dim, -1);
  for (std::size_t f = 0; f < model.fields.size(); ++f) {
    for (std::uint32_t i = 0; i < model.fields[f].size; ++i) {
      field_of[model.fields[f].offset + i] = static_cast<int>(f);
    }
  }
  const auto& nodes = model.arith.nodes();
  std::vector<Reads> reads(nodes.size());
  for (std::size_t id = 0; id < nodes.size(); ++id) {
    const ScalarNode& n = nodes[id];
    Reads r;
    if (n.op == ScalarOp::kState) {
      r.state = true;
      int f = field_of[n.index];
      if (f >= 0 && !model.fields[static_cast<std::size_t>(f)].has_bounds) r.unbounded_field = f;
    }
    for (int k = 0; k < Arity(n.op); ++k) {
      const Reads& c = reads[k == 0 ? n.a : n.b];
      r.state = r.state || c.state;
      if (r.unbounded_field < 0) r.unbounded_field = c.unbounded_field;
    }
    reads[id] = r;
  }
  return reads;
}

}  // namespace

bool Normalize(Model& model, Diagnostics& diags) {
  std::vector<Interval> iv = ScalarIntervals(model);
  std::vector<Reads> reads = ScalarReads(model);
  bool ok = true;
  for (Atom& atom : model.atoms) {
    atom.margin_range = iv[atom.margin];
    const Reads& r = reads[atom.margin];
    atom.reads_state = r.state;
    if (atom.boolean) {  // +-rho_max: no scale
      atom.scale = 1;
      atom.scale_kind = ScaleKind::kBoolean;
      continue;
    }
    if (!r.state) {
      diags.Warning(atom.range, "this comparison does not depend on the state");
    }
    if (atom.explicit_scale) {
      atom.scale_kind = ScaleKind::kExplicit;
      continue;
    }
    atom.scale = 1;
    atom.scale_kind = ScaleKind::kUnit;
    if (!model.normalize) {
      atom.unit_reason = "normalization is off";
    } else if (!r.state) {
      atom.unit_reason = "it does not read the state";
    } else if (r.unbounded_field >= 0) {
      atom.unit_reason =
          fmt::format("state field `{}` has no bounds",
                      model.fields[static_cast<std::size_t>(r.unbounded_field)].name);
    } else {
      double w = atom.margin_range.Width();
      if (!(std::isfinite(w) && w > 0)) {
        diags.Error(atom.range,
                    fmt::format("cannot normalize this comparison: over the declared bounds its "
                                "margin ranges over [{}, {}]; give it an explicit `scale`",
                                atom.margin_range.lo, atom.margin_range.hi));
        ok = false;
        continue;
      }
      atom.scale = w;
      atom.scale_kind = ScaleKind::kNormalized;
    }
  }
  if (!ok || !model.normalize) return ok;
  for (const FormulaDef& def : model.outputs) {
    const Atom* unnormalized = nullptr;
    bool scaled = false;
    for (NodeId a : model.AtomsOf(def.root)) {
      const Atom& atom = model.atoms[a];
      if (!atom.reads_state || atom.boolean) continue;
      if (atom.scale_kind == ScaleKind::kUnit) {
        if (!unnormalized) unnormalized = &atom;
      } else {
        scaled = true;
      }
    }
    if (scaled && unnormalized) {
      diags.Warning(def.range, fmt::format("formula `{}` mixes normalized and unnormalized "
                                           "comparisons, so their robustness is on different "
                                           "scales",
                                           def.name));
      diags.Note(unnormalized->range,
                 fmt::format("this comparison is not normalized: {}", unnormalized->unit_reason));
    }
  }
  return ok;
}

}  // namespace tltl
