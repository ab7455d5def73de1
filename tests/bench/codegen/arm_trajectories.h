// Seeded arm-like trajectories for the code generator's benchmarks: a planar three-link arm
// whose joint velocities follow a clamped damped random walk, with the end effector from the
// forward kinematics, in the state layout of the arm tasks (q[3], dq[3], ee[2]).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

namespace tltl::bench {

inline constexpr std::size_t kArmDim = 8;

/// Links of 0.6, 0.5 and 0.4 m, so the end effector stays in the disc of radius 1.5 inside
/// [-1.5, 1.5]^2; joint velocities follow a damped random walk (Ornstein-Uhlenbeck, clamped
/// to the declared [-2, 2] rad/s), q is integrated and wrapped to [-pi, pi]. The end effector
/// makes smooth random walks over the workspace, through goals and obstacles (about 2% of the
/// steps are inside each goal's disc). `count` trajectories of n rows each, back to back;
/// trajectory j's random stream is seeded with seed * 1000003 + j.
inline std::vector<double> ArmTrajectories(std::size_t n, std::size_t count, std::uint64_t seed) {
  constexpr double kLinks[3] = {0.6, 0.5, 0.4};
  constexpr double kDt = 0.02;      // s per step
  constexpr double kDamping = 0.5;  // 1/s
  constexpr double kSigma = 1.5;    // rad/s per sqrt(s)
  constexpr double kPi = std::numbers::pi;
  std::vector<double> out(n * count * kArmDim);
  for (std::size_t j = 0; j < count; ++j) {
    std::mt19937_64 rng(seed * 1000003 + j);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    std::normal_distribution<double> noise(0.0, 1.0);
    double q[3], dq[3] = {0, 0, 0};
    for (double& v : q) v = angle(rng);
    for (std::size_t i = 0; i < n; ++i) {
      double* const s = out.data() + (j * n + i) * kArmDim;
      double phase = 0, x = 0, y = 0;
      for (int k = 0; k < 3; ++k) {
        phase += q[k];
        x += kLinks[k] * std::cos(phase);
        y += kLinks[k] * std::sin(phase);
        s[k] = q[k];
        s[3 + k] = dq[k];
      }
      s[6] = x;
      s[7] = y;
      for (int k = 0; k < 3; ++k) {
        dq[k] += -kDamping * dq[k] * kDt + kSigma * std::sqrt(kDt) * noise(rng);
        dq[k] = std::clamp(dq[k], -2.0, 2.0);
        q[k] = std::remainder(q[k] + dq[k] * kDt, 2 * kPi);
      }
    }
  }
  return out;
}

}  // namespace tltl::bench
