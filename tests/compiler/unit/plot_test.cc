// Unit tests of `tltlc plot`'s regions and script (plot.h): circles from `dist` atoms (goal
// or obstacle by the comparison and the negations above it), boxes from bounds under one
// conjunction or alone, projection of a 3-D `dist`, atoms over other components ignored, and
// the script's objects, ranges and trajectory data.
#include "plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_util.h"

namespace tltl {
namespace {

using ::tltl::testing::Compile;
using ::tltl::testing::Compiled;

std::vector<PlotRegion> Regions(const std::string& spec, const char* x = "p[0]",
                                const char* y = "p[1]") {
  Compiled c = Compile(spec);
  EXPECT_TRUE(c.ok) << c.Render();
  std::uint32_t xi = 0, yi = 0;
  EXPECT_TRUE(FindComponent(c.model, x, xi));
  EXPECT_TRUE(FindComponent(c.model, y, yi));
  return FindPlotRegions(c.model, xi, yi);
}

TEST(PlotRegions, CirclesGoalsAndObstacles) {
  auto r = Regions(
      "state p[2], z\nconst g = [0.5, -1]\n"
      "formula f = F (dist(p, g) < 0.25) && G (dist(p, [2, 3]) > 1) && G !(dist([1, 1], p) < 2)");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].shape, PlotRegion::Shape::kCircle);
  EXPECT_TRUE(r[0].goal);
  EXPECT_EQ(r[0].cx, 0.5);
  EXPECT_EQ(r[0].cy, -1);
  EXPECT_EQ(r[0].r, 0.25);
  EXPECT_EQ(r[0].label, "dist(p, g) < 0.25");
  EXPECT_FALSE(r[1].goal);
  EXPECT_EQ(r[1].cx, 2);
  EXPECT_EQ(r[1].cy, 3);
  EXPECT_EQ(r[1].r, 1);
  // `dist(c, p)` (the point first) under a negation: inside violates.
  EXPECT_FALSE(r[2].goal);
  EXPECT_EQ(r[2].cx, 1);
  EXPECT_EQ(r[2].r, 2);
}

TEST(PlotRegions, ImpliesLeftIsNegative) {
  auto r = Regions("state p[2]\nformula f = G ((dist(p, [0, 0]) < 1) -> X (dist(p, [3, 3]) < 1))");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_FALSE(r[0].goal);
  EXPECT_TRUE(r[1].goal);
  // Used both ways: a goal (inside satisfies somewhere).
  r = Regions("state p[2]\npred at = dist(p, [0, 0]) < 1\nformula f = F at && G (at -> X !at)");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].goal);
}

TEST(PlotRegions, ProjectedAndIgnored) {
  // A 3-D distance drawn as its projection; one over p[0] and z only is not a circle here;
  // an unused predicate draws nothing.
  auto r = Regions(
      "state p[3], z\npred unused = dist(p, [9, 9, 9]) < 1\n"
      "formula f = F (dist(p, [1, 2, 3]) < 0.5) && G (dist([p[0], z], [0, 0]) > 1)");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].cx, 1);
  EXPECT_EQ(r[0].cy, 2);
  EXPECT_EQ(r[0].r, 0.5);
  // The axes picked by --x/--y in the other order.
  r = Regions("state p[2]\nformula f = F (dist(p, [1, 2]) < 0.5)", "p[1]", "p[0]");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].cx, 2);
  EXPECT_EQ(r[0].cy, 1);
}

TEST(PlotRegions, BoxesFromBounds) {
  auto r = Regions(
      "state p[2], z\nconst lo = [0.1, 0.2]\n"
      "pred slot = lo[0] < p[0] < 0.4 && lo[1] < p[1] && 2 * p[1] < 1 && z > 0\n"
      "pred wall = p[0] - 1 > 0\n"
      "formula f = F slot && G !wall");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].shape, PlotRegion::Shape::kBox);
  EXPECT_TRUE(r[0].goal);
  EXPECT_EQ(r[0].x_lo, 0.1);
  EXPECT_EQ(r[0].x_hi, 0.4);
  EXPECT_EQ(r[0].y_lo, 0.2);
  EXPECT_EQ(r[0].y_hi, 0.5);
  EXPECT_EQ(r[0].label, "lo[0] < p[0] && p[0] < 0.4 && lo[1] < p[1] && 2 * p[1] < 1");
  // A lone bound: a half-plane, here an obstacle (negated).
  EXPECT_FALSE(r[1].goal);
  EXPECT_EQ(r[1].x_lo, 1);
  EXPECT_TRUE(std::isinf(r[1].x_hi));
  EXPECT_TRUE(std::isinf(r[1].y_lo) && std::isinf(r[1].y_hi));
}

TEST(PlotRegions, NegatedConjunctionIsAnObstacle) {
  auto r = Regions("state p[2]\nformula f = G !(0 < p[0] < 1 && 0 < p[1] < 1 || p[0] > 5)");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_FALSE(r[0].goal);
  EXPECT_EQ(r[0].x_hi, 1);
  EXPECT_EQ(r[0].y_hi, 1);
  EXPECT_FALSE(r[1].goal);
  EXPECT_EQ(r[1].x_lo, 5);
}

TEST(PlotScript, ObjectsRangesAndData) {
  Compiled c = Compile(
      "spec s\nstate p[2] in [-2, 2]\nformula f = F (dist(p, [1, 1]) < 0.5) && G (p[0] < 1.5)");
  ASSERT_TRUE(c.ok) << c.Render();
  Trajectory traj;
  traj.rows = 3;
  traj.states = {0, 0, 0.5, 0.25, 3, 1};
  traj.episodes = {{"a", 0, 2, 2}, {"b", 2, 1, 4}};
  PlotOptions options;
  options.xi = 0;
  options.yi = 1;
  options.format = "svg";
  options.output = "it's.svg";
  options.title = "s";
  const std::string script = PlotScript(c.model, traj, FindPlotRegions(c.model, 0, 1), options);
  for (const char* expected : {
           "set terminal svg size 800,720",
           "set output 'it''s.svg'\n",
           "set xrange [-2.25:3.25]\n",  // the bounds and the trajectory's x = 3, 5% room
           "set yrange [-2.2:2.2]\n",
           "set object 1 rect from -2,-2 to 2,2 fs empty",
           "# goal: dist(p, [1, 1]) < 0.5\nset object 2 circle at 1,1 size 0.5 fc rgb '#2ca02c'",
           "# goal: p[0] < 1.5\nset object 3 rect from -2.25,-2.2 to 1.5,2.2 fc rgb '#2ca02c'",
           "$trajectory << EOD\n0 0 0\n0.5 0.25 1\n\n3 1 0\nEOD\n",
           "set cbrange [0:1]\n",
           "title 'trajectories (2)'",
       }) {
    EXPECT_NE(script.find(expected), std::string::npos) << expected << "\n---\n" << script;
  }
  options.output.clear();
  options.format = "png";
  const std::string piped = PlotScript(c.model, traj, FindPlotRegions(c.model, 0, 1), options);
  EXPECT_EQ(piped.find("set output"), std::string::npos);
  EXPECT_NE(piped.find("set terminal pngcairo"), std::string::npos);
  // No trajectory: the regions, no data and no colour bar.
  const std::string regions =
      PlotScript(c.model, Trajectory{}, FindPlotRegions(c.model, 0, 1), options);
  EXPECT_EQ(regions.find("$trajectory"), std::string::npos);
  EXPECT_NE(regions.find("unset colorbox\n"), std::string::npos);
  EXPECT_NE(regions.find("set object 2 circle at 1,1 size 0.5"), std::string::npos);
  EXPECT_NE(regions.find("'obstacle (inside violates)', NaN notitle\n"), std::string::npos);
}

}  // namespace
}  // namespace tltl
