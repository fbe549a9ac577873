"""The C++ PPO (Table II; what shm_train runs) and trained policies, for notebooks.

``train(steps, out_dir, ...)`` trains on the env the keyword arguments describe and writes what
shm_train writes (learning_curve.csv, eval.csv, checkpoint.shmnn, policy.shmnn). ``load_policy()``
loads such a policy.shmnn, or the shipped one, to fly a BridgeInspectionEnv.
"""
from typing import Any, Callable, Dict, Optional

from . import _core
from .env import TRAFFIC_MODES, settings_keywords, shown


def train(steps: int, out_dir: str, net: Optional[str] = None, config: Optional[str] = None,
          traffic_mode: str = "recorded", eval_episodes: int = 5, resume: bool = False,
          callback: Optional[Callable[[Dict[str, Any]], Any]] = None, **env_kwargs: Any) -> Dict[str, Any]:
    """Trains PPO for ``steps`` env steps (rounded up to whole rollouts of ppo.buffer) into ``out_dir``.

    The run is shm_train's (its folder rules, train_args.txt, evaluations every tenth of the steps):
    ``env_kwargs`` are BridgeInspectionEnv's settings (density, cars, cracks, ..., ``seed``,
    ``ppo__learning_rate=...``). ``resume=True`` continues the run in ``out_dir`` from its
    checkpoint (``shm_train --resume out_dir`` does the same). ``callback(log)`` sees a dict after
    every update (update, steps, mean_reward, steps_per_second, eval_mean_reward when evaluated);
    returning False stops training after a checkpoint. Returns the paths written and the counts.
    """
    if traffic_mode not in TRAFFIC_MODES:
        raise ValueError(f"traffic_mode={shown(traffic_mode)}: must be one of {', '.join(TRAFFIC_MODES)}")
    cb = None if callback is None else (lambda log: callback(log) is not False)
    return _core.train(net or "", config or "", settings_keywords(**env_kwargs), int(steps), str(out_dir),
                       traffic_mode, int(eval_episodes), bool(resume), cb)


class Policy:
    """A trained actor-critic: ``act(obs, action_mask)`` gives an action (greedy by default)."""

    def __init__(self, core: Any, path: str) -> None:
        self._core = core
        self.path = path

    def act(self, obs: Any, action_mask: Any) -> int:
        """The action for ``obs`` among those ``action_mask`` (int8, one per action) allows."""
        return self._core.act(obs, action_mask)

    __call__ = act


def load_policy(path: Optional[str] = None, env: Any = None, greedy: bool = True, seed: int = 0) -> Policy:
    """The policy in ``path`` (default: the shipped one, trained on the shipped bridge) for ``env``.

    ``env`` (a BridgeInspectionEnv) gives the observation size and the hidden layers of its config;
    without one the default config's are used. A file for another architecture is a ValueError.
    """
    if env is not None:
        unwrapped = getattr(env, "unwrapped", env)
        n_obs, n_act = unwrapped.observation_space.shape[0], unwrapped.action_space.n
        hidden = unwrapped.deck["hidden"]
    else:
        n_obs, n_act = _core.space_sizes("", [])
        hidden = [256, 256]
    path = str(path) if path is not None else _core.shipped_policy
    return Policy(_core.CorePolicy(path, n_obs, n_act, list(hidden), bool(greedy), int(seed)), path)
