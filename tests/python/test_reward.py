"""RobustnessReward on a small 2-D point mass written here (gymnasium is not installed, and
the wrapper must not need it): terminal and prefix-difference rewards, state_fn, checks."""

import subprocess
import sys

import numpy as np
import pytest

import tltl

SPEC = """state p[2] in [-1, 1], v[2] in [-1, 1]
const goal = [0.5, 0.5]
const obstacle = [0.0, 0.4]
formula reach = F (dist(p, goal) < 0.1) && G (dist(p, obstacle) > 0.2)
"""


class Box:
    def __init__(self, low, high, shape):
        self.low, self.high, self.shape = low, high, shape


class PointMass:
    """A 2-D point mass with velocity control; observation (p, v); truncates at `horizon`."""

    def __init__(self, horizon=30):
        self.horizon = horizon
        self.observation_space = Box(-1.0, 1.0, (4,))
        self.action_space = Box(-1.0, 1.0, (2,))
        self.metadata = {"render_modes": []}

    def reset(self, seed=None, options=None):
        self.rng = np.random.default_rng(seed)
        self.t = 0
        self.p = self.rng.uniform(-0.6, -0.4, 2)
        self.v = np.zeros(2)
        return np.concatenate([self.p, self.v]), {"t": 0}

    def step(self, action):
        self.v = np.clip(np.asarray(action, dtype=float), -1, 1)
        self.p = np.clip(self.p + 0.1 * self.v, -1, 1)
        self.t += 1
        obs = np.concatenate([self.p, self.v])
        return obs, -1.0, False, self.t >= self.horizon, {"t": self.t}


@pytest.fixture(scope="module")
def spec(cache_dir):
    return tltl.compile(SPEC, name="point", cache_dir=cache_dir)


def run(env, policy, seed=0):
    obs, info = env.reset(seed=seed)
    rewards, infos = [], []
    while True:
        obs, r, terminated, truncated, info = env.step(policy(obs))
        rewards.append(r)
        infos.append(info)
        if terminated or truncated:
            return rewards, infos


def toward_goal(obs):
    return np.clip((np.array([0.5, 0.5]) - obs[:2]) * 3, -1, 1)


def test_terminal(spec):
    env = tltl.RobustnessReward(PointMass(), spec, "reach")
    rewards, infos = run(env, toward_goal)
    assert len(rewards) == 30 and rewards[:-1] == [0.0] * 29
    assert env.states.shape == (31, 4)  # s_0 from reset, one row per step
    assert rewards[-1] == spec.reach(env.states) == infos[-1]["robustness"]
    assert infos[0]["env_reward"] == -1.0 and infos[0]["t"] == 1
    assert env.observation_space.shape == (4,) and env.action_space.shape == (2,)
    assert env.metadata == {"render_modes": []}  # other attributes pass through


def test_prefix_difference_sums_to_terminal(spec):
    env = tltl.RobustnessReward(PointMass(), spec, spec.reach, mode="prefix_difference")
    rewards, infos = run(env, toward_goal)
    states = env.states.copy()
    for t, info in enumerate(infos):
        assert info["robustness"] == spec.reach(states[: t + 2])
    assert rewards[0] == spec.reach(states[:2])
    assert rewards[5] == spec.reach(states[:7]) - spec.reach(states[:6])
    assert sum(rewards) == pytest.approx(spec.reach(states), rel=1e-12, abs=1e-12)
    # A second episode starts over.
    rewards2, _ = run(env, lambda obs: np.zeros(2), seed=1)
    assert env.states.shape == (31, 4)
    assert sum(rewards2) == pytest.approx(spec.reach(env.states), rel=1e-12, abs=1e-12)


def test_long_episode_grows_the_buffer(spec):
    env = tltl.RobustnessReward(PointMass(horizon=300), spec, "reach")
    rewards, _ = run(env, toward_goal)
    assert env.states.shape == (301, 4) and rewards[-1] == spec.reach(env.states)


def test_state_fn(cache_dir):
    spec = tltl.compile("state p[2]\nformula near = G (norm(p) < 2)\n", name="pos",
                        cache_dir=cache_dir)
    calls = []

    def state_fn(obs, info):
        calls.append(info["t"])
        return obs[:2]

    env = tltl.RobustnessReward(PointMass(horizon=5), spec, "near", state_fn=state_fn)
    rewards, _ = run(env, toward_goal)
    assert calls == [0, 1, 2, 3, 4, 5] and env.states.shape == (6, 2)
    assert rewards[-1] == spec.near(env.states)


def test_dimension_checked(spec, cache_dir):
    small = tltl.compile("state p[2]\nformula near = G (norm(p) < 2)\n", name="pos",
                         cache_dir=cache_dir)
    env = tltl.RobustnessReward(PointMass(), small, "near")
    with pytest.raises(ValueError) as e:
        env.reset()
    assert str(e.value) == "expected a (2,) state row for pos (p[2]) from the observation, got (4,)"
    env = tltl.RobustnessReward(PointMass(), spec, "reach", state_fn=lambda o, i: o[:3])
    with pytest.raises(ValueError) as e:
        env.reset()
    assert str(e.value) == ("expected a (4,) state row for point (p[2], v[2]) from "
                            "state_fn(obs, info), got (3,)")


def test_bad_arguments(spec):
    with pytest.raises(ValueError) as e:
        tltl.RobustnessReward(PointMass(), spec, "reach", mode="dense")
    assert str(e.value) == "mode must be one of 'terminal', 'prefix_difference', got 'dense'"
    with pytest.raises(KeyError):
        tltl.RobustnessReward(PointMass(), spec, "nope")
    with pytest.raises(RuntimeError) as e:
        tltl.RobustnessReward(PointMass(), spec, "reach").step(np.zeros(2))
    assert str(e.value) == "step() before reset()"


def test_no_gymnasium_import():
    code = "import sys, tltl; print('gymnasium' in sys.modules or 'gym' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
