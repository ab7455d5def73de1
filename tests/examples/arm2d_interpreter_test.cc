// The compiled task 1 and task 2 kernels (tltl_add_specs, as the trainers use them) against the
// reference interpreter on trajectories recorded from the arm: noisy rollouts of smooth random
// velocity commands, which sweep the end effector through goals and obstacles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "examples/arm2d/arm2d.h"
#include "frontend.h"
#include "interpreter.h"
#include "runtime/rng.h"
#include "task1.hpp"
#include "task2.hpp"

namespace tltl::examples {
namespace {

struct Spec {
  std::unique_ptr<SourceFile> file;
  Model model;
};

Spec Load(const std::string& path) {
  Spec spec;
  std::string text, error;
  EXPECT_TRUE(ReadFile(path, text, error)) << path << ": " << error;
  spec.file = std::make_unique<SourceFile>(path, text);
  Diagnostics diags(*spec.file);
  EXPECT_TRUE(CompileSpec(*spec.file, diags, spec.model)) << diags.Render();
  return spec;
}

// One rollout of `horizon` steps: s_0 .. s_horizon, row-major, 8 doubles per row.
std::vector<double> Record(std::size_t horizon, std::uint64_t seed) {
  Arm2dConfig config;
  config.horizon = horizon;
  const Arm2d arm(config);
  rt::Rng rng(seed);
  std::vector<double> states((horizon + 1) * 8);
  Eigen::VectorXd state(8), next(8), action(3);
  arm.Reset(rng, state);
  std::copy(state.data(), state.data() + 8, states.begin());
  Eigen::Vector3d velocity(rng.Normal(), rng.Normal(), rng.Normal());
  for (std::size_t t = 0; t < horizon; ++t) {
    for (int j = 0; j < 3; ++j) velocity[j] = 0.9 * velocity[j] + 0.5 * rng.Normal();
    action = velocity;
    arm.Step(state, action, rng, next);
    state = next;
    std::copy(state.data(), state.data() + 8, states.begin() + static_cast<long>((t + 1) * 8));
  }
  return states;
}

bool Agree(double kernel, double oracle) {
  if (kernel == oracle) return true;
  return std::fabs(kernel - oracle) <= 1e-12 * std::max(std::fabs(kernel), std::fabs(oracle));
}

TEST(Arm2dSpecs, CompiledKernelsAgreeWithTheInterpreterOnRecordedTrajectories) {
  const Spec task1_spec = Load(TLTL_ARM2D_DIR "/task1.tltl");
  const Spec task2_spec = Load(TLTL_ARM2D_DIR "/task2.tltl");
  const FormulaDef* phi1 = task1_spec.model.FindFormula("phi1");
  const FormulaDef* phi2 = task2_spec.model.FindFormula("phi2");
  ASSERT_NE(phi1, nullptr);
  ASSERT_NE(phi2, nullptr);
  std::vector<double> values;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    // Task 1 at its horizon; task 2 on shorter runs (its interpreter is about cubic in N).
    const std::vector<double> s1 = Record(200, seed);
    const std::size_t n1 = s1.size() / 8;
    const double k1 = task1::phi1(s1.data(), n1);
    const double o1 = Interpreter(task1_spec.model, s1.data(), n1).Robustness(phi1->root);
    EXPECT_TRUE(Agree(k1, o1)) << "task 1, seed " << seed << ": kernel " << k1 << ", interpreter "
                               << o1;
    const std::vector<double> s2 = Record(90, seed);
    const std::size_t n2 = s2.size() / 8;
    const double k2 = task2::phi2(s2.data(), n2);
    const double o2 = Interpreter(task2_spec.model, s2.data(), n2).Robustness(phi2->root);
    EXPECT_TRUE(Agree(k2, o2)) << "task 2, seed " << seed << ": kernel " << k2 << ", interpreter "
                               << o2;
    // The batch kernels give the same values.
    double batch1 = 0, batch2 = 0;
    task1::phi1_batch(s1.data(), n1, 1, &batch1);
    task2::phi2_batch(s2.data(), n2, 1, &batch2);
    EXPECT_EQ(batch1, k1);
    EXPECT_EQ(batch2, k2);
    EXPECT_TRUE(std::isfinite(k1) && std::isfinite(k2));
    values.push_back(k1);
    values.push_back(k2);
  }
  // The rollouts differ, so the comparison covers many distinct values.
  std::sort(values.begin(), values.end());
  EXPECT_GT(std::unique(values.begin(), values.end()) - values.begin(), 20);
}

}  // namespace
}  // namespace tltl::examples
