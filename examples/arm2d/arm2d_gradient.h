// Gradient-based learning for the 2-D arm: backpropagation through time of the arm model
// (forward kinematics and the clipped velocity dynamics) from the gradient of a smooth
// robustness, and a learner that improves the feed-forward terms k_t with Adam.
#ifndef TLTL_EXAMPLES_ARM2D_ARM2D_GRADIENT_H_
#define TLTL_EXAMPLES_ARM2D_ARM2D_GRADIENT_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "examples/arm2d/arm2d.h"
#include "runtime/adam.h"
#include "runtime/objective.h"
#include "runtime/policy.h"
#include "runtime/status.h"
#include "runtime/types.h"

namespace tltl::examples {

/// The signature of a generated smooth-robustness kernel (`NAME_smooth_grad`): returns the
/// log-sum-exp robustness of `n` row-major states at sharpness `beta` and writes
/// d rho / d states (n x state_dim, row-major) into `grad`; `work` holds work_size(n) doubles.
using SmoothGradFn = double (*)(const double* states, std::size_t n, double beta, double* grad,
                                double* work);
/// The doubles of work memory a SmoothGradFn needs for `n` rows (`NAME_grad_work_size`).
using GradWorkSizeFn = std::size_t (*)(std::size_t n);

/// A differentiable objective of a trajectory of arm states.
struct SmoothObjective {
  SmoothGradFn value_and_gradient = nullptr;
  /// May be null when the function needs no work memory.
  GradWorkSizeFn work_size = nullptr;
};

/// The forward pass of one rollout, with what the backward pass needs.
struct ArmTape {
  /// s_0 .. s_T, (T+1) x 8 (the layout of Arm2d: q, dq, ee).
  rt::RowMatrix states;
  /// The noisy velocity commands c_t = K_t s_t + k_t + command_noise * xi_t before the
  /// velocity clip, T x 3.
  rt::RowMatrix commands;
  /// q_t + dt clip(c_t) before the joint-limit clip, T x 3.
  rt::RowMatrix unclipped_angles;
};

/// Returns d ee / d q (2 x 3) of ForwardKinematics at `q`.
Eigen::Matrix<double, 2, 3> ForwardKinematicsJacobian(const std::array<double, 3>& links,
                                                      const std::array<double, 3>& q);

/// Rolls the arm out from its start pose under a_t = K_t s_t + k_t (K_t = policy.gain(t),
/// k_t = row t of `feed_forward`, T x 3) with the command noise command_noise * xi_t, where
/// xi_t is row t of `noise` (T x 3 standard normals); an empty `noise` means the noise-free
/// model. With xi drawn from an Rng in row order this is bit-identical to stepping Arm2d with
/// that Rng. `arm` and `policy` must agree on the horizon; sizes are asserted.
void ArmForward(const Arm2d& arm, const rt::LinearGaussianPolicy& policy,
                const rt::RowMatrix& feed_forward, const rt::RowMatrix& noise, ArmTape* tape);

/// Backpropagation through time: given g = d rho / d s_t for every state of `tape`
/// ((T+1) x 8, the partial derivatives of the objective), writes d rho / d k_t, the total
/// derivative through the dynamics, into `feed_forward_grad` (resized to T x 3). The noise is
/// held fixed (the reparameterisation). At the clips the derivative is the one of the branch
/// std::clamp takes: 1 inside the interval including its ends, 0 strictly beyond it, so a
/// command beyond +-max_velocity or a joint pushed past its limit passes no gradient.
void ArmBackward(const Arm2d& arm, const rt::LinearGaussianPolicy& policy, const ArmTape& tape,
                 const rt::RowMatrix& state_grad, rt::RowMatrix* feed_forward_grad);

/// Returns objective(tau) of the rollout of `feed_forward` with `noise` at sharpness `beta`
/// and writes its gradient with respect to `feed_forward` (T x 3) into `gradient`.
double SmoothValueAndGradient(const Arm2d& arm, const rt::LinearGaussianPolicy& policy,
                              const SmoothObjective& objective, double beta,
                              const rt::RowMatrix& feed_forward, const rt::RowMatrix& noise,
                              rt::RowMatrix* gradient);

/// Returns beta at `iteration` of `iterations`: geometric from `start` (iteration 0) to `end`
/// (the last iteration), beta_i = start * (end / start)^(i / (iterations - 1)).
double BetaSchedule(double start, double end, std::size_t iteration, std::size_t iterations);

/// How the gradient learner runs.
struct GradientLearnerOptions {
  std::size_t iterations = 200;
  /// Noisy rollouts per gradient estimate (their gradients are averaged); 0 means one rollout
  /// of the noise-free model.
  std::size_t rollouts = 0;
  /// The beta schedule (BetaSchedule); both positive.
  double beta_start = 50.0;
  double beta_end = 500.0;
  rt::AdamOptions adam = {.learning_rate = 0.1};
  /// Seed: rollout i of iteration j draws its noise from Rng::ForSample(seed, j, i).
  std::uint64_t seed = 0;
  /// Threads for the rollouts of one iteration (the result does not depend on it).
  unsigned num_threads = 1;
  /// Optional exact robustness, evaluated on the rollouts and logged.
  rt::KernelFn robustness = nullptr;
};

/// What one iteration did.
struct GradientIterationStats {
  std::size_t iteration = 0;
  double beta = 0.0;
  /// Mean smooth robustness of the iteration's rollouts (before the update).
  double smooth_robustness = 0.0;
  /// Mean exact robustness of the rollouts, when options.robustness is set.
  std::optional<double> robustness;
  /// Euclidean norm of the averaged gradient d rho / d k.
  double gradient_norm = 0.0;
  /// Environment steps simulated in this iteration (rollouts x horizon).
  std::size_t env_steps = 0;
  /// Wall-clock seconds of the iteration (rollouts, kernels, backward pass, update).
  double seconds = 0.0;
};

/// Called after every iteration with its statistics and the updated policy; return false to
/// stop.
using GradientCallback =
    std::function<bool(const GradientIterationStats&, const rt::LinearGaussianPolicy&)>;

/// The outcome of a gradient run.
struct GradientResult {
  /// Ok, or the error that stopped the run (earlier iterations stay in `history`).
  rt::Status status;
  /// The policy after the last update: only the k_t have changed.
  rt::LinearGaussianPolicy policy;
  std::vector<GradientIterationStats> history;
};

/// Gradient ascent on the smooth robustness: each iteration rolls out the mean feed-forward
/// k_t (the policy's Sigma_t is not used: the exploration is the command noise, through the
/// reparameterisation), averages d rho / d k over the rollouts, takes one Adam ascent step and
/// projects every k_t onto [-max_velocity, max_velocity] (beyond it the gradient is zero).
/// Fails on bad options, a policy that does not fit `arm`, or a non-finite value or gradient
/// (naming the iteration).
GradientResult TrainGradient(const Arm2d& arm, rt::LinearGaussianPolicy policy,
                             const SmoothObjective& objective,
                             const GradientLearnerOptions& options,
                             const GradientCallback& callback = nullptr);

}  // namespace tltl::examples

#endif  // TLTL_EXAMPLES_ARM2D_ARM2D_GRADIENT_H_
