// The expert baseline of the code generator benchmarks: hand-fused backward-recursion loops
// for the paper's two arm tasks (examples/arm2d/task1.tltl and task2.tltl), written as a
// careful C++ programmer would write them. They compute exactly the robustness the generated
// kernels compute (the same atoms, the same normalization scales, NaN when a state the
// formula reads is NaN), and the benchmark checks that at startup.
#pragma once

#include <cstddef>

namespace tltl::bench {

/// rho(phi1, 0, n-1) of task1 (F G at_goal && G clear); states are n rows of 8 doubles
/// (q[3], dq[3], ee[2]), row-major. NaN when n == 0 or an ee component is NaN.
double HandPhi1(const double* states, std::size_t n) noexcept;
/// `count` task1 trajectories of n rows, back to back: out[j] = HandPhi1(trajectory j).
/// Runs 8 trajectories per sweep, one per lane.
void HandPhi1Batch(const double* states, std::size_t n, std::size_t count, double* out) noexcept;

/// rho(phi2, 0, n-1) of task2 (three goals in order, three obstacles); same layout.
double HandPhi2(const double* states, std::size_t n) noexcept;
/// `count` task2 trajectories of n rows, back to back: out[j] = HandPhi2(trajectory j).
void HandPhi2Batch(const double* states, std::size_t n, std::size_t count, double* out) noexcept;

/// The atom scales the hand loops use (margin interval widths over the declared bounds box),
/// in the order of the spec's atoms; the benchmark compares them with the generated ones.
extern const double kTask1Scales[3];
extern const double kTask2Scales[6];

}  // namespace tltl::bench
