// Backpropagation through time of the 2-D arm and the Adam learner of the feed-forward terms.
#include "examples/arm2d/arm2d_gradient.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "runtime/parallel_for.h"
#include "runtime/rng.h"
#include "runtime/trainer.h"

namespace tltl::examples {
namespace {

constexpr Eigen::Index kStateDim = 8;
constexpr Eigen::Index kJoints = 3;

// True where std::clamp(v, lo, hi) returns v itself (its derivative is then 1, else 0).
bool InsideClamp(double v, double lo, double hi) { return !(v < lo) && !(hi < v); }

std::array<double, 3> Angles(const rt::RowMatrix& states, Eigen::Index row) {
  return {states(row, 0), states(row, 1), states(row, 2)};
}

}  // namespace

Eigen::Matrix<double, 2, 3> ForwardKinematicsJacobian(const std::array<double, 3>& links,
                                                      const std::array<double, 3>& q) {
  // ee = sum_i l_i (cos theta_i, sin theta_i) with theta_i = q_0 + .. + q_i, so joint j moves
  // every link i >= j: d ee / d q_j = sum_{i >= j} l_i (-sin theta_i, cos theta_i).
  Eigen::Matrix<double, 2, 3> jacobian;
  double angle = 0;
  std::array<Eigen::Vector2d, 3> terms;
  for (std::size_t i = 0; i < 3; ++i) {
    angle += q[i];
    terms[i] = links[i] * Eigen::Vector2d(-std::sin(angle), std::cos(angle));
  }
  Eigen::Vector2d tail = Eigen::Vector2d::Zero();
  for (std::size_t j = 3; j-- > 0;) {
    tail += terms[j];
    jacobian.col(static_cast<Eigen::Index>(j)) = tail;
  }
  return jacobian;
}

void ArmForward(const Arm2d& arm, const rt::LinearGaussianPolicy& policy,
                const rt::RowMatrix& feed_forward, const rt::RowMatrix& noise, ArmTape* tape) {
  const Arm2dConfig& config = arm.config();
  const auto horizon = static_cast<Eigen::Index>(arm.horizon());
  assert(policy.horizon() == arm.horizon() && feed_forward.rows() == horizon &&
         feed_forward.cols() == kJoints);
  assert(noise.size() == 0 || (noise.rows() == horizon && noise.cols() == kJoints));
  tape->states.resize(horizon + 1, kStateDim);
  tape->commands.resize(horizon, kJoints);
  tape->unclipped_angles.resize(horizon, kJoints);
  rt::Rng unused(0);  // Reset draws nothing: the arm starts at rest in its start pose
  Eigen::VectorXd state(kStateDim), action(kJoints);
  arm.Reset(unused, state);
  tape->states.row(0) = state.transpose();
  for (Eigen::Index t = 0; t < horizon; ++t) {
    policy.Act(static_cast<std::size_t>(t), state, feed_forward.row(t).transpose(), action);
    std::array<double, 3> q;
    for (Eigen::Index j = 0; j < kJoints; ++j) {
      const auto ju = static_cast<std::size_t>(j);
      // The same expressions, in the same order, as Arm2d::Step.
      const double xi = noise.size() == 0 ? 0.0 : noise(t, j);
      const double command = noise.size() == 0 ? action[j] : action[j] + config.command_noise * xi;
      const double velocity = std::clamp(command, -config.max_velocity, config.max_velocity);
      const double limit = config.joint_limit[ju];
      const double unclipped = state[j] + config.dt * velocity;
      q[ju] = std::clamp(unclipped, -limit, limit);
      tape->commands(t, j) = command;
      tape->unclipped_angles(t, j) = unclipped;
      tape->states(t + 1, j) = q[ju];
      tape->states(t + 1, 3 + j) = (q[ju] - state[j]) / config.dt;
    }
    const Eigen::Vector2d ee = ForwardKinematics(config.links, q);
    tape->states(t + 1, 6) = ee.x();
    tape->states(t + 1, 7) = ee.y();
    state = tape->states.row(t + 1).transpose();
  }
}

void ArmBackward(const Arm2d& arm, const rt::LinearGaussianPolicy& policy, const ArmTape& tape,
                 const rt::RowMatrix& state_grad, rt::RowMatrix* feed_forward_grad) {
  const Arm2dConfig& config = arm.config();
  const auto horizon = static_cast<Eigen::Index>(arm.horizon());
  assert(state_grad.rows() == horizon + 1 && state_grad.cols() == kStateDim);
  feed_forward_grad->resize(horizon, kJoints);
  // lambda = d rho / d s_{t+1}, the total derivative (through all later steps).
  Eigen::Matrix<double, kStateDim, 1> lambda = state_grad.row(horizon).transpose();
  for (Eigen::Index t = horizon - 1; t >= 0; --t) {
    // s_{t+1} = (q', (q' - q) / dt, FK(q')): the adjoint of q' collects all three.
    const Eigen::Matrix<double, 2, 3> jacobian =
        ForwardKinematicsJacobian(config.links, Angles(tape.states, t + 1));
    const Eigen::Vector3d velocity_adjoint = lambda.segment<3>(3) / config.dt;
    const Eigen::Vector3d angle_adjoint =
        lambda.head<3>() + jacobian.transpose() * lambda.tail<2>() + velocity_adjoint;
    Eigen::Matrix<double, kStateDim, 1> state_adjoint = Eigen::Matrix<double, kStateDim, 1>::Zero();
    state_adjoint.head<3>() = -velocity_adjoint;  // dq' depends on q directly
    Eigen::Vector3d command_adjoint;
    for (Eigen::Index j = 0; j < kJoints; ++j) {
      const double limit = config.joint_limit[static_cast<std::size_t>(j)];
      // q' = clamp(q + dt v): zero derivative when the joint limit clipped it.
      double velocity = 0;
      if (InsideClamp(tape.unclipped_angles(t, j), -limit, limit)) {
        state_adjoint[j] += angle_adjoint[j];
        velocity = config.dt * angle_adjoint[j];
      }
      // v = clamp(c): zero derivative when the velocity limit clipped it.
      command_adjoint[j] =
          InsideClamp(tape.commands(t, j), -config.max_velocity, config.max_velocity) ? velocity
                                                                                      : 0.0;
    }
    // c = K_t s_t + k_t + noise: d c / d k_t = I, d c / d s_t = K_t.
    feed_forward_grad->row(t) = command_adjoint.transpose();
    state_adjoint += policy.gain(static_cast<std::size_t>(t)).transpose() * command_adjoint;
    lambda = state_grad.row(t).transpose() + state_adjoint;
  }
}

double SmoothValueAndGradient(const Arm2d& arm, const rt::LinearGaussianPolicy& policy,
                              const SmoothObjective& objective, double beta,
                              const rt::RowMatrix& feed_forward, const rt::RowMatrix& noise,
                              rt::RowMatrix* gradient) {
  ArmTape tape;
  ArmForward(arm, policy, feed_forward, noise, &tape);
  const std::size_t rows = arm.horizon() + 1;
  rt::RowMatrix state_grad = rt::RowMatrix::Zero(static_cast<Eigen::Index>(rows), kStateDim);
  std::vector<double> work(objective.work_size ? objective.work_size(rows) : 0);
  const double value =
      objective.value_and_gradient(tape.states.data(), rows, beta, state_grad.data(), work.data());
  ArmBackward(arm, policy, tape, state_grad, gradient);
  return value;
}

double BetaSchedule(double start, double end, std::size_t iteration, std::size_t iterations) {
  if (iterations <= 1) return start;
  const double fraction = static_cast<double>(iteration) / static_cast<double>(iterations - 1);
  return start * std::pow(end / start, fraction);
}

namespace {

// Buffers of one rollout, reused across iterations.
struct RolloutWork {
  rt::RowMatrix noise;
  ArmTape tape;
  rt::RowMatrix state_grad;
  rt::RowMatrix gradient;
  std::vector<double> work;
  double smooth = 0;
  double exact = 0;
};

rt::Status CheckOptions(const Arm2d& arm, const rt::LinearGaussianPolicy& policy,
                        const SmoothObjective& objective, const GradientLearnerOptions& options) {
  if (policy.state_dim() != arm.state_dim() || policy.action_dim() != arm.action_dim() ||
      policy.horizon() != arm.horizon()) {
    return rt::Status::Error(
        fmt::format("policy ({} x {}, horizon {}) does not fit the arm ({} x {}, horizon {})",
                    policy.state_dim(), policy.action_dim(), policy.horizon(), arm.state_dim(),
                    arm.action_dim(), arm.horizon()));
  }
  if (objective.value_and_gradient == nullptr) {
    return rt::Status::Error("no smooth objective given");
  }
  if (options.iterations == 0 || options.iterations > rt::kMaxIterations) {
    return rt::Status::Error(fmt::format("iterations must be in [1, {}], got {}",
                                         rt::kMaxIterations, options.iterations));
  }
  if (options.rollouts > rt::kMaxSamples) {
    return rt::Status::Error(fmt::format("rollouts per iteration must be at most {}, got {}",
                                         rt::kMaxSamples, options.rollouts));
  }
  if (!(options.beta_start > 0) || !(options.beta_end > 0) || !std::isfinite(options.beta_start) ||
      !std::isfinite(options.beta_end)) {
    return rt::Status::Error(fmt::format("beta schedule must be positive and finite ({} -> {})",
                                         options.beta_start, options.beta_end));
  }
  return rt::Status::Ok();
}

}  // namespace

GradientResult TrainGradient(const Arm2d& arm, rt::LinearGaussianPolicy policy,
                             const SmoothObjective& objective,
                             const GradientLearnerOptions& options,
                             const GradientCallback& callback) {
  GradientResult result{rt::Status::Ok(), std::move(policy), {}};
  if (rt::Status s = CheckOptions(arm, result.policy, objective, options); !s.ok()) {
    result.status = std::move(s);
    return result;
  }
  const auto horizon = static_cast<Eigen::Index>(arm.horizon());
  const std::size_t rows = arm.horizon() + 1;
  auto adam = rt::Adam::Create(arm.horizon() * 3, options.adam);
  if (!adam.ok()) {
    result.status = adam.status();
    return result;
  }
  rt::RowMatrix feed_forward(horizon, kJoints);
  for (Eigen::Index t = 0; t < horizon; ++t) {
    feed_forward.row(t) = result.policy.mean(static_cast<std::size_t>(t)).transpose();
  }
  const std::size_t num_rollouts = std::max<std::size_t>(options.rollouts, 1);
  std::vector<RolloutWork> rollouts(num_rollouts);
  for (RolloutWork& r : rollouts) {
    r.state_grad = rt::RowMatrix::Zero(static_cast<Eigen::Index>(rows), kStateDim);
    r.work.resize(objective.work_size ? objective.work_size(rows) : 0);
  }
  const double max_velocity = arm.config().max_velocity;
  rt::RowMatrix gradient(horizon, kJoints);
  for (std::size_t it = 0; it < options.iterations; ++it) {
    const auto start = std::chrono::steady_clock::now();
    GradientIterationStats stats;
    stats.iteration = it;
    stats.beta = BetaSchedule(options.beta_start, options.beta_end, it, options.iterations);
    const rt::LinearGaussianPolicy& current = result.policy;
    rt::Status status = rt::ParallelFor(num_rollouts, options.num_threads, [&](std::size_t i) {
      RolloutWork& r = rollouts[i];
      if (options.rollouts == 0) {
        r.noise.resize(0, 0);
      } else {
        rt::Rng rng = rt::Rng::ForSample(options.seed, it, i);
        r.noise.resize(horizon, kJoints);
        for (Eigen::Index t = 0; t < horizon; ++t) {
          for (Eigen::Index j = 0; j < kJoints; ++j) r.noise(t, j) = rng.Normal();
        }
      }
      ArmForward(arm, current, feed_forward, r.noise, &r.tape);
      r.smooth = objective.value_and_gradient(r.tape.states.data(), rows, stats.beta,
                                              r.state_grad.data(), r.work.data());
      if (!std::isfinite(r.smooth) || !r.state_grad.allFinite()) {
        return rt::Status::Error(
            fmt::format("iteration {}, rollout {}: non-finite smooth robustness or gradient ({})",
                        it, i, r.smooth));
      }
      ArmBackward(arm, current, r.tape, r.state_grad, &r.gradient);
      if (options.robustness) r.exact = options.robustness(r.tape.states.data(), rows);
      return rt::Status::Ok();
    });
    if (!status.ok()) {
      result.status = std::move(status);
      return result;
    }
    gradient.setZero();
    double smooth = 0, exact = 0;
    for (const RolloutWork& r : rollouts) {  // in order: the sum does not depend on threads
      gradient += r.gradient;
      smooth += r.smooth;
      exact += r.exact;
    }
    gradient /= static_cast<double>(num_rollouts);
    stats.smooth_robustness = smooth / static_cast<double>(num_rollouts);
    if (options.robustness) stats.robustness = exact / static_cast<double>(num_rollouts);
    stats.gradient_norm = gradient.norm();
    stats.env_steps = num_rollouts * arm.horizon();
    Eigen::Map<Eigen::VectorXd> params(feed_forward.data(), feed_forward.size());
    const Eigen::Map<const Eigen::VectorXd> flat(gradient.data(), gradient.size());
    if (rt::Status s = adam->Ascend(flat, params); !s.ok()) {
      result.status = rt::Status::Error(fmt::format("iteration {}: {}", it, s.message()));
      return result;
    }
    params = params.cwiseMax(-max_velocity).cwiseMin(max_velocity);
    for (Eigen::Index t = 0; t < horizon; ++t) {
      if (rt::Status s =
              result.policy.SetMean(static_cast<std::size_t>(t), feed_forward.row(t).transpose());
          !s.ok()) {
        result.status = rt::Status::Error(fmt::format("iteration {}: {}", it, s.message()));
        return result;
      }
    }
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.history.push_back(stats);
    if (callback && !callback(stats, result.policy)) break;
  }
  return result;
}

}  // namespace tltl::examples
