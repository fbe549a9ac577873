"""gymnasium.vector's VectorEnv base and AutoresetMode (Gymnasium >= 1.0), as documented."""
from enum import Enum


class AutoresetMode(Enum):
    NEXT_STEP = "NextStep"
    SAME_STEP = "SameStep"
    DISABLED = "Disabled"


class VectorEnv:
    metadata = {}
    num_envs = 0
    observation_space = action_space = single_observation_space = single_action_space = None

    def reset(self, *, seed=None, options=None):
        raise NotImplementedError

    def step(self, actions):
        raise NotImplementedError

    def close(self, **kwargs):
        pass

    @property
    def unwrapped(self):
        return self
