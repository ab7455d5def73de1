// `tltlc plot SPEC [TRAJ] --x A --y B -o OUT.png|OUT.svg [--script FILE]`: the command behind
// the subcommand, on a compiled spec (main.cc loads it and parses the flags).
#pragma once

#include <string>

#include "model.h"

namespace tltl {

struct PlotRequest {
  std::string spec_path, traj_path;  // TRAJ: a CSV, a .npy or `-`; empty: none
  std::string x, y;                  // state components, as in a CSV header
  std::string output;                // the picture (.png or .svg), or ""
  std::string script;                // where to write the gnuplot script ("-": stdout), or ""
};

/// The usage problem of `request` (no output at all, an output that is neither .png nor .svg,
/// an output that is an input), or "".
std::string PlotUsageProblem(const PlotRequest& request);

/// Reads the trajectory, finds the regions, writes the script (when asked) and the picture
/// through gnuplot (when asked), each through a temporary file renamed over the target.
/// Messages go to stderr. Returns the exit status: 0, or 1 for bad input or a missing or
/// failing gnuplot.
int RunPlot(const Model& model, const PlotRequest& request);

}  // namespace tltl
