"""The planar three-link arm of examples/arm2d in numpy (the same model as arm2d.h: velocity
commands clipped to +-2 rad/s, joint limits, dt = 0.05 s, links 0.5, 0.4, 0.3 m), vectorized
over many rollouts, and a one-rollout environment with the gymnasium Env protocol."""

import numpy as np

LINKS = np.array([0.5, 0.4, 0.3])
DT = 0.05
MAX_VELOCITY = 2.0
JOINT_LIMIT = np.array([3.1416, 2.6, 2.6])


def forward_kinematics(q):
    """End-effector positions of joint angles q (..., 3), angles relative to the previous link."""
    angles = np.cumsum(q, axis=-1)
    return np.stack([(LINKS * np.cos(angles)).sum(-1), (LINKS * np.sin(angles)).sum(-1)], -1)


def rollouts(commands, noise=0.05, rng=None):
    """States (count, T + 1, 8) = (q, dq, ee) of `commands` (count, T, 3) joint velocities from
    the stretched pose, with Gaussian command noise of standard deviation `noise`."""
    count, horizon, _ = commands.shape
    if noise and rng is not None:
        commands = commands + rng.normal(0.0, noise, commands.shape)
    dq = np.clip(commands, -MAX_VELOCITY, MAX_VELOCITY)
    q = np.zeros((count, horizon + 1, 3))
    for t in range(horizon):  # joint limits make this a recurrence, not a cumsum
        q[:, t + 1] = np.clip(q[:, t] + DT * dq[:, t], -JOINT_LIMIT, JOINT_LIMIT)
    velocity = np.concatenate([np.zeros((count, 1, 3)), np.diff(q, axis=1) / DT], axis=1)
    return np.concatenate([q, velocity, forward_kinematics(q)], axis=-1)


class Arm2dEnv:
    """One arm rollout as an environment: reset() -> (obs, info), step(a) -> (obs, reward,
    terminated, truncated, info); the observation is the state row, the reward 0."""

    observation_space = None
    action_space = None

    def __init__(self, horizon=200, noise=0.05):
        self.horizon, self.noise = horizon, noise

    def reset(self, seed=None, options=None):
        self.rng = np.random.default_rng(seed)
        self.t = 0
        self.state = np.zeros(8)
        self.state[6:] = forward_kinematics(self.state[:3])
        return self.state.copy(), {}

    def step(self, action):
        dq = np.clip(np.asarray(action) + self.rng.normal(0, self.noise, 3), -MAX_VELOCITY,
                     MAX_VELOCITY)
        q = np.clip(self.state[:3] + DT * dq, -JOINT_LIMIT, JOINT_LIMIT)
        self.state = np.concatenate([q, (q - self.state[:3]) / DT, forward_kinematics(q)])
        self.t += 1
        return self.state.copy(), 0.0, False, self.t >= self.horizon, {}
