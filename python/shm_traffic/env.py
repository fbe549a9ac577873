"""BridgeInspectionEnv: the paper's UAV bridge-deck inspection MDP under SUMO traffic, Gymnasium API.

One step: the UAV moves one cell (up, down, left, right) or pauses (Alg. 1); SUMO advances by the
step's duration; the camera frame is rendered and the detector reports cracks. The observation is a
float32 vector in [0, 1] (the C++ env's layout); ``info["action_mask"]`` is Alg. 1's mask, int8, one per
action; the step that ends an episode carries the episode's metrics in its info.
"""
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from . import _core
from .spaces import HAVE_GYMNASIUM, Box, Discrete, gymnasium

_Base = gymnasium.Env if HAVE_GYMNASIUM else object

TRAFFIC_MODES = ("per-episode", "recorded", "continuing")

Keywords = List[Tuple[str, str]]


def shown(value: Any, limit: int = 200) -> str:
    """``repr(value)`` for a message, cut to ``limit`` characters with its length, as the C++ errors cut."""
    text = repr(value)
    return text if len(text) <= limit else f"{text[:limit]}... ({len(text)} characters)"


def _yaml(value: Any) -> str:
    """A Python value as the YAML text the config reader parses."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_yaml(v) for v in value) + "]"
    return str(value)


def settings_keywords(**settings: Any) -> Keywords:
    """The (keyword, YAML text) pairs the C++ run spec reads, the ``None`` ones left out.

    A run-spec keyword (``_core.run_settings()``: density, incidents, cars, cracks, false_cracks,
    detector) sets its config key; any other is a config key with ``__`` for the dots
    (``env__max_steps=500`` sets ``env.max_steps``). The C++ side checks every value and names key,
    value and range in the ValueError.
    """
    return [(k, _yaml(v)) for k, v in settings.items() if v is not None]


class BridgeInspectionEnv(_Base):
    """The inspection env; see the module docstring.

    ``net``: a SUMO .net.xml (default: the config's, else the shipped 800 m x 600 m bridge). The run
    settings, each ``None`` for the config's value (``_core.run_settings()`` lists them with their
    keys and defaults, as ``shm_cosim --help`` does): ``density`` ("jam": a signal at every deck exit,
    so queues stand on the deck), ``cars`` >= 0 keeps exactly that many vehicles on the deck (paper:
    2), ``cracks``, ``false_cracks``, ``detector`` and ``incidents`` (vehicles stopped in deck lanes per
    episode, traffic.incident_duration_s each, as shm_cosim --incidents). ``config``: a YAML file as
    for shm_cosim. ``traffic_mode``: "per-episode" (a fresh SUMO run per episode, the main job's way),
    "recorded" (one run recorded once and replayed; SUMO leaves the loop) or "continuing".
    libsumo holds one simulation per process: one live env per process (VectorEnv uses workers).
    A call out of order (``step``, ``action_masks``, ``metrics`` or ``render`` before the first ``reset``,
    any call after ``close``) raises RuntimeError.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, net: Optional[str] = None, density: Optional[str] = None, cars: Optional[int] = None,
                 cracks: Optional[int] = None, false_cracks: Optional[int] = None, detector: Optional[str] = None,
                 incidents: Optional[int] = None, config: Optional[str] = None, render_mode: Optional[str] = None,
                 traffic_mode: str = "per-episode", **overrides: Any) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode={shown(render_mode)}: must be None or 'rgb_array'")
        if traffic_mode not in TRAFFIC_MODES:
            raise ValueError(f"traffic_mode={shown(traffic_mode)}: must be one of {', '.join(TRAFFIC_MODES)}")
        kv = settings_keywords(density=density, cars=cars, cracks=cracks, false_cracks=false_cracks,
                               detector=detector, incidents=incidents, **overrides)
        self.render_mode = render_mode
        self._core = _core.CoreEnv(str(net or ""), str(config or ""), kv, traffic_mode, 1)
        self._n_obs = self._core.observation_size
        # Every observation entry is a share or a flag: in [0, 1] (env/observation.hpp).
        self.observation_space = Box(low=0.0, high=1.0, shape=(self._n_obs,), dtype=np.float32)
        self.action_space = Discrete(self._core.num_actions)
        self._rng = np.random.default_rng()
        self._started = False
        self._episode = False
        self._done = False

    def _live(self, method: str, episode: bool = True) -> Any:
        """The C++ env for ``method``; RuntimeError once closed or, when ``episode``, before the first reset()."""
        if self._core is None:
            raise RuntimeError(f"{method}() on a closed BridgeInspectionEnv: make a new one")
        if episode and not self._episode:
            raise RuntimeError(f"{method}() before reset(): call reset() first")
        return self._core

    @property
    def deck(self) -> Dict[str, Any]:
        """Grid size, cell side, surveyable cells, step limit and net of this env."""
        return self._live("deck", episode=False).describe()

    def _episode_seed(self, seed: Optional[int]) -> int:
        if HAVE_GYMNASIUM:
            super().reset(seed=seed)
            rng = self.np_random
        else:
            if seed is not None or not self._started:
                self._rng = np.random.default_rng(seed)
            rng = self._rng
        self._started = True
        # The C++ env is deterministic per episode seed; the seeded generator picks them in turn.
        return int(rng.integers(0, 2**63))

    def reset(self, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None
              ) -> Tuple[np.ndarray, Dict[str, Any]]:
        """Starts an episode: (observation, info). The same ``seed`` replays the same episodes."""
        core = self._live("reset", episode=False)
        obs = core.reset(self._episode_seed(seed))
        self._episode = True
        self._done = False
        return obs, {"action_mask": core.action_mask()}

    def step(self, action: int) -> Tuple[np.ndarray, float, bool, bool, Dict[str, Any]]:
        """(observation, reward, terminated, truncated, info); terminated once the survey is complete."""
        core = self._live("step")
        if self._done:
            raise RuntimeError("step() after the episode ended: call reset()")
        if not self.action_space.contains(action):
            raise ValueError(f"action {shown(action)} is not in {self.action_space}")
        obs, reward, terminated, truncated, info = core.step(int(action))
        info["action_mask"] = core.action_mask()
        if terminated or truncated:
            self._done = True
            info["episode"] = core.metrics()
        return obs, float(reward), bool(terminated), bool(truncated), info

    def action_masks(self) -> np.ndarray:
        """The current mask (int8), the name sb3-contrib's MaskablePPO looks for."""
        return self._live("action_masks").action_mask()

    def metrics(self) -> Dict[str, Any]:
        """The episode's figures so far (as in summary.json)."""
        return self._live("metrics").metrics()

    def render(self) -> Optional[np.ndarray]:
        """The camera frame under the UAV, HxWx3 uint8, for render_mode="rgb_array"; else None."""
        core = self._live("render")
        if self.render_mode != "rgb_array":
            return None
        return core.frame()

    def close(self) -> None:
        """Ends the env's SUMO run; the env cannot be used afterwards (closing again does nothing)."""
        self._core = None
        if HAVE_GYMNASIUM:
            super().close()
