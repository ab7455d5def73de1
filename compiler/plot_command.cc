// `tltlc plot` (plot_command.h): validation, the script from plot.h, gnuplot from gnuplot.h.
#include "plot_command.h"

#include <cstdio>
#include <tuple>

#include <fmt/format.h>

#include "diagnostics.h"
#include "gnuplot.h"
#include "output_file.h"
#include "plot.h"
#include "trajectory_input.h"

namespace tltl {

namespace {

bool EndsWith(const std::string& s, const char* suffix) {
  const std::string t = suffix;
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

}  // namespace

std::string PlotUsageProblem(const PlotRequest& r) {
  if (r.output.empty() && r.script.empty()) {
    return "give the picture to write (-o OUT.png or -o OUT.svg), the script (--script FILE), "
           "or both";
  }
  if (!r.output.empty() && !EndsWith(r.output, ".png") && !EndsWith(r.output, ".svg")) {
    return fmt::format("the output `{}` must end in .png or .svg (the picture's format)",
                       EscapeControlBytes(r.output));
  }
  for (const std::string* out : {&r.output, &r.script}) {
    for (const std::string* in : {&r.spec_path, &r.traj_path}) {
      if (!out->empty() && *out != "-" && !in->empty() && SameFile(*out, *in)) {
        return fmt::format("the output `{}` is the input `{}`; refusing to overwrite it",
                           EscapeControlBytes(*out), EscapeControlBytes(*in));
      }
    }
  }
  if (!r.output.empty() && r.output == r.script) return "-o and --script name the same file";
  return "";
}

int RunPlot(const Model& model, const PlotRequest& r) {
  PlotOptions options;
  for (auto [name, index, flag] :
       {std::tuple{&r.x, &options.xi, "--x"}, std::tuple{&r.y, &options.yi, "--y"}}) {
    if (!FindComponent(model, *name, *index)) {
      fmt::print(stderr,
                 "{}: error: {} `{}` is not a state component of the spec (its components: {} "
                 ".. {})\n",
                 r.spec_path, flag, EscapeControlBytes(*name),
                 model.state_dim ? model.ComponentName(0) : "none",
                 model.state_dim ? model.ComponentName(model.state_dim - 1) : "none");
      return 1;
    }
  }
  if (options.xi == options.yi) {
    fmt::print(stderr, "{}: error: --x and --y are both `{}`; plot two different components\n",
               r.spec_path, r.x);
    return 1;
  }
  Trajectory traj;  // no TRAJ: the regions only
  std::string error, note;
  if (!r.traj_path.empty() && !ReadTrajectory(r.traj_path, model, traj, error, note)) {
    fmt::print(stderr, "{}\n", error);
    return 1;
  }
  if (!note.empty()) fmt::print(stderr, "{}\n", note);
  const std::vector<PlotRegion> regions = FindPlotRegions(model, options.xi, options.yi);
  options.title = model.name;
  options.format = EndsWith(r.output, ".svg") ? "svg" : "png";

  if (!r.script.empty()) {
    options.output = r.output;  // the saved script draws into the picture's file
    const std::string script = PlotScript(model, traj, regions, options);
    if (r.script == "-") {
      std::fwrite(script.data(), 1, script.size(), stdout);
      if (std::fflush(stdout) != 0) return 1;
    } else if (!WriteOutputFile(r.script, script, error)) {
      fmt::print(stderr, "{}: error: cannot write the gnuplot script: {}\n",
                 EscapeControlBytes(r.script), error);
      return 1;
    }
  }
  if (r.output.empty()) return 0;
  const std::string gnuplot = FindOnPath("gnuplot");
  if (gnuplot.empty()) {
    fmt::print(stderr,
               "tltlc: error: gnuplot not found on PATH (install it, e.g. the Debian package "
               "gnuplot-nox; or write the script with --script FILE and run it elsewhere)\n");
    return 1;
  }
  options.output.clear();  // gnuplot writes the picture to its standard output
  std::string picture;
  if (!RunGnuplot(gnuplot, PlotScript(model, traj, regions, options), picture, error)) {
    fmt::print(stderr, "tltlc: error: {}\n", error);
    return 1;
  }
  if (!WriteOutputFile(r.output, picture, error)) {
    fmt::print(stderr, "{}: error: cannot write the picture: {}\n", EscapeControlBytes(r.output),
               error);
    return 1;
  }
  return 0;
}

}  // namespace tltl
