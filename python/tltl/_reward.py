"""RobustnessReward: wraps an environment with the gymnasium Env protocol and pays the
robustness of a spec's formula over the episode's states (without importing gymnasium)."""

import numpy as np

_MODES = ("terminal", "prefix_difference")


class RobustnessReward:
    """Records the state row of every observation (``state_fn(obs, info)``, default: the
    observation itself) and pays, with ``mode="terminal"``, the robustness of the whole
    episode at its last step (0 before), or with ``mode="prefix_difference"``,
    ``rho(s_0..s_t) - rho(s_0..s_{t-1})`` at step t, where the first step pays
    ``rho(s_0..s_1)``: the rewards sum to the terminal robustness. The prefix values come
    from the formula's online monitor (``formula.monitor()``), equal to the formula on the
    recorded prefix: O(1) per step for the monitor's constant-memory fragment.
    The environment's own reward goes to ``info["env_reward"]``, the current robustness to
    ``info["robustness"]``."""

    def __init__(self, env, spec, formula, mode="terminal", state_fn=None):
        if mode not in _MODES:
            raise ValueError(f"mode must be one of {', '.join(map(repr, _MODES))}, got {mode!r}")
        self.env = env
        self.spec = spec
        self.formula = spec[formula] if isinstance(formula, str) else formula
        self.mode = mode
        self.state_fn = state_fn
        self._states = np.empty((64, spec.state_dim))
        self._n = 0
        self._last = 0.0  # rho of the prefix paid so far
        self._monitor = self.formula.monitor() if mode == "prefix_difference" else None
        self._rho = 0.0  # the monitor's value after the last row

    # The gymnasium attributes, passed through.
    @property
    def observation_space(self):
        return self.env.observation_space

    @property
    def action_space(self):
        return self.env.action_space

    @property
    def unwrapped(self):
        return getattr(self.env, "unwrapped", self.env)

    def __getattr__(self, attr):  # metadata, render_mode, render, ... of the wrapped env
        if attr.startswith("_") or attr == "env":
            raise AttributeError(attr)
        return getattr(self.env, attr)

    @property
    def states(self):
        """The episode's state rows so far, (steps + 1, state_dim) (a view)."""
        return self._states[: self._n]

    def _record(self, obs, info):
        row = self.state_fn(obs, info) if self.state_fn is not None else obs
        row = np.asarray(row, dtype=np.float64)
        if row.shape != (self.spec.state_dim,):
            source = "state_fn(obs, info)" if self.state_fn is not None else "the observation"
            raise ValueError(f"expected a ({self.spec.state_dim},) state row for "
                             f"{self.spec.layout} from {source}, got {row.shape}")
        if self._n == len(self._states):
            grown = np.empty((2 * len(self._states), self.spec.state_dim))
            grown[: self._n] = self._states[: self._n]
            self._states = grown
        self._states[self._n] = row
        self._n += 1
        if self._monitor is not None:
            self._rho = self._monitor.push(row)

    def reset(self, *, seed=None, options=None):
        obs, info = self.env.reset(seed=seed, options=options)
        self._n = 0
        self._last = 0.0
        if self._monitor is not None:
            self._monitor.reset()
        self._record(obs, info)
        return obs, info

    def step(self, action):
        if self._n == 0:
            raise RuntimeError("step() before reset()")
        obs, env_reward, terminated, truncated, info = self.env.step(action)
        self._record(obs, info)
        info = dict(info)
        info["env_reward"] = env_reward
        if self.mode == "terminal":
            if terminated or truncated:
                reward = self.formula(self._states[: self._n])
                info["robustness"] = reward
            else:
                reward = 0.0
        else:
            rho = self._rho  # the monitor's, equal to self.formula(self.states)
            reward = 0.0 if rho == self._last else rho - self._last  # inf - inf is not NaN
            self._last = rho
            info["robustness"] = rho
        return obs, reward, terminated, truncated, info

    def close(self):
        close = getattr(self.env, "close", None)
        return close() if close is not None else None
