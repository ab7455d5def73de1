// `tltlc plot`: the regions a spec's atoms describe in the plane of two state components, and
// the gnuplot script that draws them with the declared bounds and a trajectory coloured by
// time. Finding regions reads only the model (no source text); the script is deterministic.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model.h"
#include "trajectory_csv.h"

namespace tltl {

/// A region of the (x, y) plane that atoms of the spec describe.
struct PlotRegion {
  enum class Shape { kCircle, kBox };
  Shape shape = Shape::kCircle;
  /// True when being inside satisfies the atoms where the formulas use them (a goal: `dist <
  /// r`, a conjunction of bounds); false for an obstacle (`dist > r`, or a negated region).
  bool goal = true;
  double cx = 0, cy = 0, r = 0;  // kCircle: the centre and radius
  // kBox: the sides; an unbounded side is +-infinity.
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  std::string label;  // kCircle: the atom's text; kBox: the atoms' texts joined by " && "
};

/// The regions over state components `xi` and `yi` (xi != yi), in a deterministic order
/// (circles by atom, then boxes by formula node). Circles: atoms whose margin is `r - d` or
/// `d - r` for `d` the Euclidean distance of the state to a constant point over both
/// components (other components of a longer `dist` are projected away). Boxes: the bounds
/// `x < c`, `c < x` (any linear function of one component) under one conjunction, or alone.
/// Goal or obstacle: whether inside satisfies the atom at one place where a formula uses it
/// (under an even number of negations; the left of `->` counts as one).
std::vector<PlotRegion> FindPlotRegions(const Model& model, std::uint32_t xi, std::uint32_t yi);

struct PlotOptions {
  std::uint32_t xi = 0, yi = 0;  // the state components on the axes
  /// `png` or `svg`: the gnuplot terminal (pngcairo, svg).
  std::string format = "png";
  /// The file named by `set output`; empty: no `set output` (gnuplot writes to stdout).
  std::string output;
  std::string title;  // the plot's title (the spec's name)
};

/// The gnuplot script: terminal, ranges (the declared bounds, the regions and the trajectory),
/// the bounds as a dashed rectangle, the regions shaded (green goals, red obstacles), and the
/// trajectory `traj` (every episode; none when it has no rows) as lines and points coloured
/// by time step.
std::string PlotScript(const Model& model, const Trajectory& traj,
                       const std::vector<PlotRegion>& regions, const PlotOptions& options);

/// The index of the state component named `name` (`ee[0]`, `grip`), or false.
bool FindComponent(const Model& model, const std::string& name, std::uint32_t& index);

}  // namespace tltl
