// The per-step cost line of the generated header's banner (docs/codegen.md) against the single
// kernel it describes (the value kernel's own line when it takes square roots after the sweep or
// its top layer after the loop). For random formulas without bounded operators, over both
// rho_max settings and with and without NaN-covered nodes, the min/max and square roots in the
// emitted loop body are counted in the text; the doubles of state are counted in the
// declarations before the loop. Bounded operators run loops whose trip counts the text does not
// show, so a few of them are checked against hand-counted figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <regex>
#include <string>

#include "codegen.h"
#include "test_util.h"

namespace tltl {
namespace {

using testing::Compile;

struct Cost {
  int sqrt = -1, minmax = -1, state = -1;
};

// The banner's figures for formula `name` (linear kernels only): its sweep's, or with `value`,
// its value kernel's when that line is there (square roots after the sweep, or the top layer
// after the loop), else the sweep's.
Cost BannerCost(const std::string& header, const std::string& name, bool value = false) {
  const std::string head = "//   " + name + ": linear[^\n]*\n//     ";
  const std::string figures = "(\\d+) sqrt, (\\d+) min/max,[^;]*; (\\d+) doubles of state";
  std::smatch m;
  Cost c;
  const bool found =
      (value && std::regex_search(
                    header, m,
                    std::regex(head + "[^\n]*\n//     value kernel: [^\n]*\n//     " + figures))) ||
      std::regex_search(header, m, std::regex(head + figures));
  if (!found) return c;
  c.sqrt = std::stoi(m[1]);
  c.minmax = std::stoi(m[2]);
  c.state = std::stoi(m[3]);
  return c;
}

int Count(const std::string& text, const std::regex& pattern) {
  return static_cast<int>(
      std::distance(std::sregex_iterator(text.begin(), text.end(), pattern), {}));
}

// What the text of the single kernel `name` shows: min/max and sqrt calls in the loop, and
// the doubles declared before it (arrays by their size), `result` and the block buffers (not
// kept from step to step) not included.
Cost TextCost(const std::string& header, const std::string& name) {
  Cost c;
  const std::string start =
      "inline double " + name + "(const double* states, std::size_t n) noexcept {";
  const std::size_t a = header.find(start);
  if (a == std::string::npos) return c;
  const std::size_t loop = header.find("for (std::size_t i = n; i-- > 0;)", a);
  std::size_t end = header.find("\n}\n", a);
  // The square roots after the sweep and the top layer after the loop are not in its steps.
  for (const char* after : {"// The square roots of the hoisted", "// The top layer, from"}) {
    end = std::min(end, header.find(after, a));
  }
  if (loop == std::string::npos || end == std::string::npos || loop > end) return c;
  const std::string before = header.substr(a, loop - a);
  const std::string body = header.substr(loop, end - loop);
  c.minmax = Count(body, std::regex(R"(detail::(min|max)(_fast)?\()"));
  // A block's roots: one sqrt_lanes per 8 steps, the first without an offset past the half.
  c.sqrt = Count(body, std::regex(R"(sqrt\(|sqrt_lanes\(\w+ \+ half\))"));
  c.state = 0;
  const std::regex scalar(R"(\n  double (\w+) = )"), array(R"(\n  double (?!blk_)\w+\[(\d+)\])");
  for (auto it = std::sregex_iterator(before.begin(), before.end(), scalar);
       it != std::sregex_iterator(); ++it) {
    if ((*it)[1] != "result") ++c.state;
  }
  for (auto it = std::sregex_iterator(before.begin(), before.end(), array);
       it != std::sregex_iterator(); ++it) {
    c.state += std::stoi((*it)[1]);
  }
  return c;
}

// A random formula of depth <= `depth` over four atoms and the unbounded operators.
std::string RandomFormula(std::mt19937& rng, int depth) {
  static const char* const kAtoms[] = {"(x < 0)", "(y > 0.5)", "(dist([x, y], [0.5, 0]) < 1)",
                                       "(x - y > 0)"};
  static const char* const kUnary[] = {"!", "X ", "F ", "G "};
  static const char* const kBinary[] = {" && ", " || ", " -> ", " U ", " T "};
  const int pick = static_cast<int>(rng() % 10);
  if (depth == 0 || pick < 2) return kAtoms[rng() % 4];
  if (pick < 5) return std::string(kUnary[rng() % 4]) + "(" + RandomFormula(rng, depth - 1) + ")";
  return "(" + RandomFormula(rng, depth - 1) + kBinary[rng() % 5] + RandomFormula(rng, depth - 1) +
         ")";
}

std::string Header(const std::string& spec) {
  testing::Compiled c = Compile(spec);
  EXPECT_TRUE(c.ok) << c.Render();
  EmitOptions options;
  options.source_name = "test.tltl";
  options.source_text = spec;
  return EmitHeader(c.model, options);
}

TEST(CostLine, MatchesTheEmittedSingleKernelOnRandomUnboundedFormulas) {
  std::mt19937 rng(11);
  int checked = 0, values = 0;
  for (int k = 0; k < 300; ++k) {
    const std::string formula = RandomFormula(rng, 4);
    std::string spec = "spec cost\nstate x, y\noption normalize = off\n";
    if (k % 2 == 1) spec += "option rho_max = 0.75\n";
    spec += "formula f = " + formula + "\n";
    const std::string header = Header(spec);
    const Cost banner = BannerCost(header, "f", /*value=*/true);
    if (banner.minmax < 0) continue;  // not a linear kernel
    const Cost text = TextCost(header, "f");
    values += header.find("value kernel: ") != std::string::npos;
    EXPECT_EQ(banner.minmax, text.minmax) << spec;
    EXPECT_EQ(banner.sqrt, text.sqrt) << spec;
    EXPECT_EQ(banner.state, text.state) << spec;
    ++checked;
  }
  EXPECT_GT(checked, 150);  // most random formulas are linear
  EXPECT_GT(values, 0);     // and some take their square roots after the sweep
}

TEST(CostLine, TheValueKernelLineMatchesItsText) {
  const char* const formulas[] = {
      "F G (dist([x, y], [0.5, 0]) < 1) && G (norm([x, y]) > 0.5 && dist([x, y], [0, 1]) > 0.2)",
      "G (dist([x, y], [0.5, 0]) < 1) && ((x < 0) U (y > 0))",
      "F (dist([x, y], [0.5, 0]) < 1 || G (dist([x, y], [0.5, 0]) < 1)) || X (x < 0)",
      "G (norm([x, y]) > 0.5) && F (dist([x, y], [0, 1]) < 0.5) && G (x < 0) || !(x > y)",
  };
  for (const char* formula : formulas) {
    const std::string spec = std::string("spec cost\nstate x, y\noption normalize = off\n") +
                             "formula f = " + formula + "\n";
    const std::string header = Header(spec);
    ASSERT_NE(header.find("value kernel: "), std::string::npos) << formula;
    const Cost banner = BannerCost(header, "f", /*value=*/true);
    const Cost text = TextCost(header, "f");
    EXPECT_EQ(banner.minmax, text.minmax) << formula;
    EXPECT_EQ(banner.sqrt, text.sqrt) << formula;
    EXPECT_EQ(banner.state, text.state) << formula;
  }
}

TEST(CostLine, BoundedOperatorsCountTheirLoops) {
  struct Case {
    const char* formula;
    int minmax, state;
  };
  const Case cases[] = {
      {"F[2,5] (x < 0)", 3, 6},                  // a scan of b[2..5]: 3 max; a buffer of 6
      {"G[0,9] (x < 0)", 3, 12},                 // van Herk, W = 10: 2 + 1 amortized; b[11], run
      {"F[3,10] (x < 0)", 3, 14},                // van Herk, W = 8: b[9], run, a ring of 4
      {"(x < 0) U[1,3] (y > 0)", 9, 8},          // 3 per k in [1, 3]; buffers of p and q, 4 each
      {"(x < 0) U[0,2] (y > 0)", 8, 6},          // the run's first value is a copy
      {"G (x < 0) && F (y > 0)", 3, 3},          // 1 + 1 + the &&; g, g and the NaN flag
      {"(x < 0) T (y > 0)", 3, 3},               // covered (x < 0 all steps but the last)
      {"(x < 0) U (y > 0)", 2, 2},               // the same: u and the NaN flag
      {"G (x < 0) && (x < 0) T (y > 0)", 5, 4},  // covered T, rho_max infinite: no split term
      {"X (x < 0) U G (y > 0)", 3, 4},           // u, x, g and the NaN flag
  };
  for (const Case& c : cases) {
    const std::string spec = std::string("spec cost\nstate x, y\noption normalize = off\n") +
                             "formula f = " + c.formula + "\n";
    const Cost banner = BannerCost(Header(spec), "f");
    EXPECT_EQ(banner.minmax, c.minmax) << c.formula;
    EXPECT_EQ(banner.state, c.state) << c.formula;
  }
}

}  // namespace
}  // namespace tltl
