// The regions of `tltlc plot` (pattern matching on the arithmetic DAG of each atom's margin,
// polarity through the formula DAG) and the gnuplot script (plot.h).
#include "plot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

namespace tltl {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kNoComponent = std::numeric_limits<std::uint32_t>::max();
constexpr const char* kGoalColor = "#2ca02c";
constexpr const char* kObstacleColor = "#d62728";

// Where formulas use a node: 1 = under an even number of negations, 2 = an odd one.
using Polarity = unsigned;
Polarity Flip(Polarity p) { return ((p & 1u) << 1) | ((p & 2u) >> 1); }

// The polarity of every atom and of every formula node, from the formulas' roots down.
struct Polarities {
  std::vector<Polarity> node;
  std::vector<Polarity> atom;
};

Polarities ComputePolarities(const Model& model) {
  const auto& nodes = model.formulas.nodes();
  Polarities p;
  p.node.assign(nodes.size(), 0);
  p.atom.assign(model.atoms.size(), 0);
  for (const FormulaDef& f : model.outputs) p.node[f.root] |= 1u;
  // Children have smaller ids than their parents: one pass from the top down.
  for (std::size_t id = nodes.size(); id-- > 0;) {
    const Polarity m = p.node[id];
    if (m == 0) continue;
    const FormulaNode& n = nodes[id];
    switch (n.op) {
      case FormulaOp::kTrue:
      case FormulaOp::kFalse:
        break;
      case FormulaOp::kAtom:
        p.atom[n.a] |= m;
        break;
      case FormulaOp::kNot:
        p.node[n.a] |= Flip(m);
        break;
      case FormulaOp::kImplies:
        p.node[n.a] |= Flip(m);
        p.node[n.b] |= m;
        break;
      default:
        p.node[n.a] |= m;
        if (IsBinary(n.op)) p.node[n.b] |= m;
        break;
    }
  }
  return p;
}

// a * s[component] + b, or a constant (component kNoComponent).
struct Linear {
  std::uint32_t component = kNoComponent;
  double a = 0, b = 0;
};

std::optional<Linear> AsLinear(const ScalarGraph& g, NodeId id) {
  const ScalarNode& n = g.node(id);
  switch (n.op) {
    case ScalarOp::kConst:
      return Linear{kNoComponent, 0, n.value};
    case ScalarOp::kState:
      return Linear{n.index, 1, 0};
    case ScalarOp::kNeg: {
      auto x = AsLinear(g, n.a);
      if (!x) return std::nullopt;
      return Linear{x->component, -x->a, -x->b};
    }
    case ScalarOp::kAdd:
    case ScalarOp::kSub: {
      auto x = AsLinear(g, n.a), y = AsLinear(g, n.b);
      if (!x || !y) return std::nullopt;
      if (x->component != kNoComponent && y->component != kNoComponent &&
          x->component != y->component) {
        return std::nullopt;
      }
      const double sign = n.op == ScalarOp::kAdd ? 1 : -1;
      return Linear{x->component != kNoComponent ? x->component : y->component, x->a + sign * y->a,
                    x->b + sign * y->b};
    }
    case ScalarOp::kMul: {
      auto x = AsLinear(g, n.a), y = AsLinear(g, n.b);
      if (!x || !y) return std::nullopt;
      if (x->component != kNoComponent && y->component != kNoComponent) return std::nullopt;
      const Linear& k = x->component == kNoComponent ? *x : *y;  // the constant factor
      const Linear& v = x->component == kNoComponent ? *y : *x;
      return Linear{v.component, v.a * k.b, v.b * k.b};
    }
    case ScalarOp::kDiv: {
      auto x = AsLinear(g, n.a), y = AsLinear(g, n.b);
      if (!x || !y || y->component != kNoComponent || y->b == 0) return std::nullopt;
      return Linear{x->component, x->a / y->b, x->b / y->b};
    }
    default:
      return std::nullopt;
  }
}

// The centre's coordinates on `xi` and `yi` when `id` is a sum of squares (s_i - c_i)^2 over
// distinct components that include both (a `dist` or `norm` before its square root).
bool AsCentre(const ScalarGraph& g, NodeId id, std::uint32_t xi, std::uint32_t yi, double& cx,
              double& cy) {
  std::vector<NodeId> stack = {id};
  std::vector<std::uint32_t> seen;
  bool has_x = false, has_y = false;
  while (!stack.empty()) {
    const ScalarNode& n = g.node(stack.back());
    stack.pop_back();
    if (n.op == ScalarOp::kAdd) {
      stack.push_back(n.a);
      stack.push_back(n.b);
      continue;
    }
    if (n.op != ScalarOp::kSquare) return false;
    auto term = AsLinear(g, n.a);
    if (!term || term->component == kNoComponent || std::abs(term->a) != 1) return false;
    if (std::find(seen.begin(), seen.end(), term->component) != seen.end()) return false;
    seen.push_back(term->component);
    const double centre = -term->b / term->a;  // (a s + b)^2 = (s - centre)^2 for a = +-1
    if (term->component == xi) {
      has_x = true;
      cx = centre;
    } else if (term->component == yi) {
      has_y = true;
      cy = centre;
    }
  }
  return has_x && has_y;
}

// A circle when `margin` is `r - sqrt(S)` (inside satisfies) or `sqrt(S) - r` (outside does).
bool AsCircle(const ScalarGraph& g, NodeId margin, std::uint32_t xi, std::uint32_t yi,
              PlotRegion& out) {
  const ScalarNode& n = g.node(margin);
  if (n.op != ScalarOp::kSub) return false;
  const bool inside = g.IsConst(n.a);
  const NodeId root = inside ? n.b : n.a;
  const NodeId radius = inside ? n.a : n.b;
  if (!g.IsConst(radius) || g.node(root).op != ScalarOp::kSqrt) return false;
  out.shape = PlotRegion::Shape::kCircle;
  out.r = g.ConstValue(radius);
  out.goal = inside;
  return out.r > 0 && AsCentre(g, g.node(root).a, xi, yi, out.cx, out.cy);
}

// A bound on `xi` or `yi`: the margin a s + b > 0 with a != 0.
struct Bound {
  bool on_x = true;
  bool lower = true;  // s > value; else s < value
  double value = 0;
};

std::optional<Bound> AsBound(const ScalarGraph& g, NodeId margin, std::uint32_t xi,
                             std::uint32_t yi) {
  auto lin = AsLinear(g, margin);
  if (!lin || lin->a == 0 || (lin->component != xi && lin->component != yi)) return std::nullopt;
  return Bound{lin->component == xi, lin->a > 0, -lin->b / lin->a};
}

// The leaves of the conjunction at `id` (through nested &&).
void ConjunctionLeaves(const FormulaGraph& f, NodeId id, std::vector<NodeId>& leaves) {
  const FormulaNode& n = f.node(id);
  if (n.op != FormulaOp::kAnd) {
    leaves.push_back(id);
    return;
  }
  ConjunctionLeaves(f, n.a, leaves);
  ConjunctionLeaves(f, n.b, leaves);
}

std::string Quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    const auto b = static_cast<unsigned char>(c);
    if (c == '\'') {
      out += "''";
    } else if (b >= 0x20 && b < 0x7f) {
      out += c;
    } else {
      out += '?';
    }
  }
  return out + "'";
}

// Shortest round-trip decimal (the values are finite).
std::string Num(double v) { return fmt::format("{}", v); }

}  // namespace

bool FindComponent(const Model& model, const std::string& name, std::uint32_t& index) {
  for (std::uint32_t i = 0; i < model.state_dim; ++i) {
    if (model.ComponentName(i) == name) {
      index = i;
      return true;
    }
  }
  return false;
}

std::vector<PlotRegion> FindPlotRegions(const Model& model, std::uint32_t xi, std::uint32_t yi) {
  const Polarities pol = ComputePolarities(model);
  const ScalarGraph& g = model.arith;
  std::vector<PlotRegion> regions;
  auto add = [&](const PlotRegion& r) {
    for (const PlotRegion& o : regions) {
      if (o.shape == r.shape && o.goal == r.goal && o.cx == r.cx && o.cy == r.cy && o.r == r.r &&
          o.x_lo == r.x_lo && o.x_hi == r.x_hi && o.y_lo == r.y_lo && o.y_hi == r.y_hi) {
        return;
      }
    }
    regions.push_back(r);
  };
  // Circles, atom by atom. Inside is good when the atom says so (`<`) and is used with
  // positive polarity, or says the opposite under a negation.
  for (std::size_t k = 0; k < model.atoms.size(); ++k) {
    if (pol.atom[k] == 0) continue;
    PlotRegion c;
    if (!AsCircle(g, model.atoms[k].margin, xi, yi, c)) continue;
    const bool less = c.goal;
    c.goal = less ? (pol.atom[k] & 1u) != 0 : (pol.atom[k] & 2u) != 0;
    c.label = model.atoms[k].text;
    add(c);
  }
  // Boxes: the bounds under each outermost conjunction, then lone bounds.
  const FormulaGraph& f = model.formulas;
  const auto& nodes = f.nodes();
  std::vector<bool> under_and(nodes.size(), false);
  for (std::size_t id = 0; id < nodes.size(); ++id) {
    if (nodes[id].op != FormulaOp::kAnd) continue;
    for (NodeId child : {nodes[id].a, nodes[id].b}) {
      if (nodes[child].op == FormulaOp::kAnd) under_and[child] = true;
    }
  }
  std::vector<bool> in_box(model.atoms.size(), false);
  auto box_of = [&](const std::vector<NodeId>& atoms, Polarity p) {
    PlotRegion b;
    b.shape = PlotRegion::Shape::kBox;
    b.x_lo = b.y_lo = -kInf;
    b.x_hi = b.y_hi = kInf;
    b.goal = (p & 1u) != 0;
    bool any = false;
    for (NodeId a : atoms) {
      auto bound = AsBound(g, model.atoms[a].margin, xi, yi);
      if (!bound) continue;
      any = true;
      in_box[a] = true;
      double& lo = bound->on_x ? b.x_lo : b.y_lo;
      double& hi = bound->on_x ? b.x_hi : b.y_hi;
      if (bound->lower) {
        lo = std::max(lo, bound->value);
      } else {
        hi = std::min(hi, bound->value);
      }
      b.label += (b.label.empty() ? "" : " && ") + model.atoms[a].text;
    }
    if (any && b.x_lo < b.x_hi && b.y_lo < b.y_hi) add(b);
  };
  for (std::size_t id = 0; id < nodes.size(); ++id) {
    if (nodes[id].op != FormulaOp::kAnd || under_and[id] || pol.node[id] == 0) continue;
    std::vector<NodeId> leaves, atoms;
    ConjunctionLeaves(f, static_cast<NodeId>(id), leaves);
    for (NodeId leaf : leaves) {
      if (nodes[leaf].op == FormulaOp::kAtom) atoms.push_back(nodes[leaf].a);
    }
    box_of(atoms, pol.node[id]);
  }
  for (std::size_t k = 0; k < model.atoms.size(); ++k) {
    if (pol.atom[k] == 0 || in_box[k]) continue;
    box_of({static_cast<NodeId>(k)}, pol.atom[k]);
  }
  return regions;
}

std::string PlotScript(const Model& model, const Trajectory& traj,
                       const std::vector<PlotRegion>& regions, const PlotOptions& options) {
  const std::uint32_t dim = model.state_dim;
  const std::string xname = model.ComponentName(options.xi);
  const std::string yname = model.ComponentName(options.yi);
  // The declared bounds of the two fields.
  auto field_of = [&](std::uint32_t i) -> const Field& {
    for (const Field& fd : model.fields) {
      if (i >= fd.offset && i < fd.offset + fd.size) return fd;
    }
    return model.fields.front();
  };
  const Field& fx = field_of(options.xi);
  const Field& fy = field_of(options.yi);
  const bool bounded = fx.has_bounds && fy.has_bounds;

  // The ranges: everything drawn, with 5% room.
  double x_lo = kInf, x_hi = -kInf, y_lo = kInf, y_hi = -kInf;
  auto take = [](double v, double& lo, double& hi) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  };
  if (fx.has_bounds) take(fx.lo, x_lo, x_hi), take(fx.hi, x_lo, x_hi);
  if (fy.has_bounds) take(fy.lo, y_lo, y_hi), take(fy.hi, y_lo, y_hi);
  for (std::size_t t = 0; t < traj.rows; ++t) {
    take(traj.states[t * dim + options.xi], x_lo, x_hi);
    take(traj.states[t * dim + options.yi], y_lo, y_hi);
  }
  for (const PlotRegion& r : regions) {
    if (r.shape == PlotRegion::Shape::kCircle) {
      take(r.cx - r.r, x_lo, x_hi), take(r.cx + r.r, x_lo, x_hi);
      take(r.cy - r.r, y_lo, y_hi), take(r.cy + r.r, y_lo, y_hi);
    } else {
      take(r.x_lo, x_lo, x_hi), take(r.x_hi, x_lo, x_hi);
      take(r.y_lo, y_lo, y_hi), take(r.y_hi, y_lo, y_hi);
    }
  }
  auto pad = [](double& lo, double& hi) {
    if (!(lo <= hi)) lo = -1, hi = 1;
    const double room = hi > lo ? 0.05 * (hi - lo) : 0.5;
    lo -= room;
    hi += room;
  };
  pad(x_lo, x_hi);
  pad(y_lo, y_hi);

  std::string s;
  auto line = [&](const std::string& text) { s += text + "\n"; };
  line(fmt::format(
      "# Generated by tltlc plot: the regions of spec `{}`'s atoms in the plane ({}, {}),",
      model.name, xname, yname));
  line(
      "# goals (inside satisfies) green, obstacles red, and the trajectory coloured by time step.");
  if (options.format == "svg") {
    line("set terminal svg size 800,720 font 'sans,11' dynamic");
  } else {
    line("set terminal pngcairo size 800,720 font 'sans,11'");
  }
  if (!options.output.empty()) line("set output " + Quote(options.output));
  line("set title " + Quote(options.title));
  line("set xlabel " + Quote(xname));
  line("set ylabel " + Quote(yname));
  line("set size ratio -1");
  line("set grid");
  line("set key outside top center horizontal");
  line(fmt::format("set xrange [{}:{}]", Num(x_lo), Num(x_hi)));
  line(fmt::format("set yrange [{}:{}]", Num(y_lo), Num(y_hi)));
  const bool with_trajectory = traj.rows > 0;
  if (with_trajectory) {
    std::size_t longest = 1;
    if (traj.episodes.empty()) {
      longest = traj.rows;
    } else {
      for (const Episode& ep : traj.episodes) longest = std::max(longest, ep.rows);
    }
    line(fmt::format("set cbrange [0:{}]", std::max<std::size_t>(longest, 2) - 1));
    line("set cblabel 'time step'");
    line("set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')");
  } else {
    line("unset colorbox");
  }
  int id = 1;
  if (bounded) {
    line(fmt::format("# the declared bounds: {} in [{}, {}], {} in [{}, {}]", xname, Num(fx.lo),
                     Num(fx.hi), yname, Num(fy.lo), Num(fy.hi)));
    line(
        fmt::format("set object {} rect from {},{} to {},{} fs empty border lc rgb '#888888' "
                    "dt 2 back",
                    id++, Num(fx.lo), Num(fy.lo), Num(fx.hi), Num(fy.hi)));
  }
  for (const PlotRegion& r : regions) {
    const char* color = r.goal ? kGoalColor : kObstacleColor;
    line(fmt::format("# {}: {}", r.goal ? "goal" : "obstacle", r.label));
    if (r.shape == PlotRegion::Shape::kCircle) {
      line(
          fmt::format("set object {} circle at {},{} size {} fc rgb '{}' fs transparent solid "
                      "0.3 border lc rgb '{}' back",
                      id++, Num(r.cx), Num(r.cy), Num(r.r), color, color));
    } else {
      // Open sides end at the edge of the plot.
      line(
          fmt::format("set object {} rect from {},{} to {},{} fc rgb '{}' fs transparent solid "
                      "0.3 border lc rgb '{}' back",
                      id++, Num(std::max(r.x_lo, x_lo)), Num(std::max(r.y_lo, y_lo)),
                      Num(std::min(r.x_hi, x_hi)), Num(std::min(r.y_hi, y_hi)), color, color));
    }
  }
  const std::string goal_key = fmt::format(
      "plot keyentry with boxes fc rgb '{}' fs transparent solid 0.3 title "
      "'goal (inside satisfies)', \\",
      kGoalColor);
  const std::string obstacle_key = fmt::format(
      "     keyentry with boxes fc rgb '{}' fs transparent solid 0.3 title "
      "'obstacle (inside violates)'",
      kObstacleColor);
  if (!with_trajectory) {
    line(goal_key);
    line(obstacle_key + ", NaN notitle");  // gnuplot needs one plot that is not a key entry
    return s;
  }
  // The trajectory: x, y, time step; a blank line between episodes.
  line("$trajectory << EOD");
  std::vector<Episode> episodes = traj.episodes;
  if (episodes.empty()) episodes.push_back({"", 0, traj.rows, 0});
  for (std::size_t e = 0; e < episodes.size(); ++e) {
    if (e > 0) line("");
    for (std::size_t t = 0; t < episodes[e].rows; ++t) {
      const double* row = traj.states.data() + (episodes[e].first_row + t) * dim;
      line(fmt::format("{} {} {}", Num(row[options.xi]), Num(row[options.yi]), t));
    }
  }
  line("EOD");
  line(goal_key);
  line(obstacle_key + ", \\");
  line(fmt::format(
      "     $trajectory using 1:2:3 with linespoints lw 1.5 pt 7 ps 0.5 lc palette "
      "title '{}'",
      episodes.size() == 1 ? "trajectory" : fmt::format("trajectories ({})", episodes.size())));
  return s;
}

}  // namespace tltl
