"""A stand-in for the gymnasium package (not in Debian) so the tests can take shm_traffic's Gymnasium
path: only what shm_traffic uses, behaving as Gymnasium's documentation states
(gymnasium.farama.org: Env, register/make, spaces, vector). It is no Gymnasium: the tests check
shm_traffic against the documented contract, not against this code's cleverness."""
import importlib

import numpy as np

from . import spaces, vector  # noqa: F401  (gymnasium.spaces and gymnasium.vector are attributes)

__version__ = "1.0.0-test"


class Env:
    """gymnasium.Env: reset(seed=...) reseeds np_random; unwrapped is the env itself."""

    metadata = {"render_modes": []}
    render_mode = None
    spec = None
    action_space = None
    observation_space = None
    _np_random = None
    _np_random_seed = None

    def step(self, action):
        raise NotImplementedError

    def reset(self, *, seed=None, options=None):
        # As Gymnasium's Env.reset: a seed re-creates the generator; none keeps the current one.
        if seed is not None:
            self._np_random = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))
            self._np_random_seed = seed

    def render(self):
        raise NotImplementedError

    def close(self):
        pass

    @property
    def unwrapped(self):
        return self

    @property
    def np_random(self):
        if self._np_random is None:
            seq = np.random.SeedSequence()
            self._np_random = np.random.Generator(np.random.PCG64(seq))
            self._np_random_seed = seq.entropy
        return self._np_random

    @property
    def np_random_seed(self):
        return self._np_random_seed


class Wrapper(Env):
    """What gymnasium.make returns around the env: attribute access goes to the wrapped env."""

    def __init__(self, env):
        self.env = env

    def __getattr__(self, name):
        return getattr(self.env, name)

    def step(self, action):
        return self.env.step(action)

    def reset(self, *, seed=None, options=None):
        return self.env.reset(seed=seed, options=options)

    def render(self):
        return self.env.render()

    def close(self):
        return self.env.close()

    @property
    def unwrapped(self):
        return self.env.unwrapped


class EnvSpec:
    def __init__(self, id, entry_point, kwargs):
        self.id, self.entry_point, self.kwargs = id, entry_point, dict(kwargs)


registry = {}


def register(id, entry_point, **kwargs):
    registry[id] = EnvSpec(id, entry_point, kwargs.get("kwargs", {}))


def make(id, **kwargs):
    """The registered env built with the spec's keyword arguments updated by ``kwargs``."""
    spec = registry[id]
    module, name = spec.entry_point.split(":")
    env = getattr(importlib.import_module(module), name)(**{**spec.kwargs, **kwargs})
    env.unwrapped.spec = spec
    return Wrapper(env)
