"""shm_traffic: UAV bridge-deck inspection under live SUMO traffic, from Python.

- ``BridgeInspectionEnv(...)``: the inspection MDP with the Gymnasium API (a gymnasium.Env when
  gymnasium is installed; importing this package then registers "shm_traffic/BridgeInspection-v0").
- ``VectorEnv(n, **kwargs)``: n envs stepped at once, Gymnasium's vector API (worker processes for
  live SUMO, threads for recorded traffic).
- ``train(...)`` / ``load_policy(...)``: the C++ PPO trainer and trained policies.
"""
from ._core import set_image_threads
from .env import BridgeInspectionEnv
from .spaces import HAVE_GYMNASIUM
from .training import Policy, load_policy, train
from .vector import VectorEnv

__all__ = ["BridgeInspectionEnv", "VectorEnv", "train", "load_policy", "Policy", "set_image_threads"]

if HAVE_GYMNASIUM:
    import gymnasium

    if "shm_traffic/BridgeInspection-v0" not in gymnasium.registry:
        gymnasium.register(id="shm_traffic/BridgeInspection-v0", entry_point="shm_traffic.env:BridgeInspectionEnv")
