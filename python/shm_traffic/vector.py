"""VectorEnv: n BridgeInspectionEnvs stepped together, Gymnasium's vector API.

libsumo holds one simulation per process and is not thread-safe, so sub-envs with live SUMO traffic
live in worker processes of their own; observations, rewards, end flags and masks come back through
shared memory (one batched numpy array each, written in place by the workers), the per-env info
through a pipe. Sub-envs that need no SUMO after they are made (traffic_mode="recorded": SUMO ran
once, when the env was made; "continuing" with traffic__backend "none" or "fcd") run in threads of
this process instead: the C++ step releases the GIL, so they step side by side without pipes.
``backend="auto"`` picks threads exactly then. Autoreset follows Gymnasium's default, next-step: the step after a
sub-env's episode ended resets it (its action is ignored) and returns the new episode's first
observation with reward 0. ``info`` is Gymnasium's batched dict: per key an array over the envs and
a boolean "_key" array saying which envs set it. A worker that dies raises one RuntimeError naming
it and its exit code.

Besides Gymnasium's lockstep ``step``, EnvPool's asynchronous API: ``async_reset()``, then
``recv()`` returns the first sub-envs to finish (``batch_size`` of them, ``info["env_id"]`` says
which) and ``send(actions, env_ids)`` steps those again. A slow step or a reset of one sub-env then
holds up no other, which lockstep stepping cannot avoid.
"""
import multiprocessing as mp
import multiprocessing.connection
import os
import traceback
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait
from multiprocessing import shared_memory
from typing import Any, Dict, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from .env import BridgeInspectionEnv, settings_keywords, shown
from .spaces import HAVE_GYMNASIUM, Box, Discrete, gymnasium

_Base = gymnasium.vector.VectorEnv if HAVE_GYMNASIUM else object

BACKENDS = ("auto", "processes", "threads")


def _env_settings(kwargs):
    """The keyword arguments that are config settings (not net, config, render or traffic mode)."""
    return {k: v for k, v in kwargs.items() if k not in ("net", "config", "render_mode", "traffic_mode")}


def _run(env, index, cmd, arg, arrays):
    """One command ("reset" with a seed, "step" with an action) of sub-env ``index``: its results
    into row ``index`` of the batched arrays; returns its info without the mask."""
    obs, rew, term, trunc, mask = arrays
    if cmd == "reset":
        o, info = env.reset(seed=arg)
        r, te, tr = 0.0, False, False
    else:
        o, r, te, tr, info = env.step(arg)
    obs[index] = o
    rew[index], term[index], trunc[index] = r, te, tr
    mask[index] = info.pop("action_mask")
    return info


def _worker(index, kwargs, names, shapes, pipe):
    shms = [shared_memory.SharedMemory(name=n) for n in names]
    arrays = [np.ndarray(s, dtype=d, buffer=m.buf) for m, (s, d) in zip(shms, shapes)]
    try:
        env = BridgeInspectionEnv(**kwargs)
        pipe.send(("ready", None))
        while True:
            cmd, arg = pipe.recv()
            if cmd not in ("reset", "step"):
                break
            pipe.send(("ok", _run(env, index, cmd, arg, arrays)))
        env.close()
    except KeyboardInterrupt:
        pass
    except Exception as e:  # reported to the parent as one error
        pipe.send(("error", f"{type(e).__name__}: {e}\n{traceback.format_exc()}"))
    finally:
        del arrays
        for m in shms:
            m.close()
        pipe.close()


def needs_sumo(kwargs: Dict[str, Any]) -> bool:
    """Whether the envs ``kwargs`` describe call SUMO (one simulation per process, not thread-safe)
    after they are made: per-episode traffic starts SUMO, or reads the net through it, at every
    reset; continuing live traffic steps it. Recorded traffic ran SUMO once, when the env was made."""
    mode = kwargs.get("traffic_mode", "per-episode")
    if mode == "recorded":
        return False
    if mode == "per-episode":
        return True
    backend = _core.traffic_backend(kwargs.get("config") or "", settings_keywords(**_env_settings(kwargs)))
    return backend not in ("none", "fcd")


class VectorEnv(_Base):
    """``n`` sub-envs built with ``BridgeInspectionEnv(**kwargs)``, each in a worker process or, for
    traffic that needs no live SUMO, a thread of this process (``backend``: "auto", "processes",
    "threads"; the choice is ``self.backend``).

    ``reset(seed=s)`` seeds sub-env i with s + i (Gymnasium's convention for an int seed).
    ``batch_size`` (1 to n, default n) is how many sub-envs ``recv()`` returns at a time.
    A call out of order (``step``, ``send`` or ``action_masks`` before the first ``reset`` or
    ``async_reset``, any call after ``close``) raises RuntimeError.
    """

    metadata = {"autoreset_mode": "NextStep"}

    def __init__(self, n: int, backend: str = "auto", batch_size: Optional[int] = None, **kwargs: Any) -> None:
        self._closed = True
        self._started = False
        if int(n) < 1:
            raise ValueError(f"n={shown(n)}: needs at least one env")
        self.batch_size = int(n) if batch_size is None else int(batch_size)
        if not 1 <= self.batch_size <= int(n):
            raise ValueError(f"batch_size={shown(batch_size)}: must be between 1 and n={n}")
        if kwargs.get("render_mode") not in (None,):
            raise ValueError("VectorEnv renders nothing: leave render_mode unset")
        if backend not in BACKENDS:
            raise ValueError(f"backend={shown(backend)}: must be one of {', '.join(BACKENDS)}")
        self.num_envs = int(n)
        # Sizes (and the settings' validity) from the config alone: no SUMO in this process.
        n_obs, n_act = _core.space_sizes(kwargs.get("config") or "", settings_keywords(**_env_settings(kwargs)))
        live = needs_sumo(kwargs)
        if backend == "threads" and live:
            raise ValueError(f"backend='threads': traffic_mode={shown(kwargs.get('traffic_mode', 'per-episode'))} "
                             "calls SUMO while the envs run, and SUMO is one simulation per process and not "
                             "thread-safe; use backend='processes', or traffic_mode='recorded'")
        self.backend = backend if backend != "auto" else ("processes" if live else "threads")
        self.single_observation_space = Box(0.0, 1.0, shape=(n_obs,), dtype=np.float32)
        self.single_action_space = Discrete(n_act)
        self.observation_space = Box(0.0, 1.0, shape=(self.num_envs, n_obs), dtype=np.float32)
        if HAVE_GYMNASIUM:
            self.action_space = gymnasium.spaces.MultiDiscrete(np.full(self.num_envs, n_act))
            mode = getattr(gymnasium.vector, "AutoresetMode", None)  # gymnasium >= 1.0 names the mode
            if mode is not None:
                self.metadata = {"autoreset_mode": mode.NEXT_STEP}
        shapes = [((self.num_envs, n_obs), np.float32), ((self.num_envs,), np.float64),
                  ((self.num_envs,), np.bool_), ((self.num_envs,), np.bool_), ((self.num_envs, n_act), np.int8)]
        self._ended = np.zeros(self.num_envs, dtype=bool)
        self._pending = {}  # sub-env -> its call in flight (a future, or True for a worker)
        if self.backend == "threads":
            self._start_threads(kwargs, shapes)
        else:
            self._start_processes(kwargs, shapes)

    def _start_threads(self, kwargs, shapes):
        self._shms = []
        self._obs, self._rew, self._term, self._trunc, self._mask = (np.zeros(s, dtype=d) for s, d in shapes)
        # Made one after another: a recording runs SUMO, one simulation at a time.
        self._envs = []
        self._closed = False
        for _ in range(self.num_envs):
            self._envs.append(BridgeInspectionEnv(**kwargs))
        self._pool = ThreadPoolExecutor(max_workers=self.num_envs, thread_name_prefix="shm_traffic-env")

    def _start_processes(self, kwargs, shapes):
        self._shms = [shared_memory.SharedMemory(create=True, size=max(1, int(np.prod(s)) * np.dtype(d).itemsize))
                      for s, d in shapes]
        self._obs, self._rew, self._term, self._trunc, self._mask = (
            np.ndarray(s, dtype=d, buffer=m.buf) for m, (s, d) in zip(self._shms, shapes))
        ctx = mp.get_context("spawn")  # a fresh interpreter: nothing of the parent's SUMO state
        if "traffic__run_ahead" not in kwargs and self.num_envs >= (os.cpu_count() or 1):
            # Workers with a core each leave none for SUMO to run ahead on (traffic.run_ahead auto).
            kwargs = dict(kwargs, traffic__run_ahead="off")
        self._pipes, self._procs = [], []
        self._closed = False
        for i in range(self.num_envs):
            parent, child = ctx.Pipe()
            p = ctx.Process(target=_worker, args=(i, kwargs, [m.name for m in self._shms], shapes, child),
                            daemon=True, name=f"shm_traffic-env-{i}")
            p.start()
            child.close()
            self._pipes.append(parent)
            self._procs.append(p)
        for i in range(self.num_envs):
            self._receive(i)

    def _receive(self, i):
        try:
            status, payload = self._pipes[i].recv()
        except (EOFError, ConnectionError):
            self._procs[i].join(timeout=5)
            code = self._procs[i].exitcode
            self.close()
            raise RuntimeError(f"shm_traffic.VectorEnv: worker {i} (pid {self._procs[i].pid}) died "
                               f"with exit code {code}") from None
        if status == "error":
            self.close()
            raise RuntimeError(f"shm_traffic.VectorEnv: worker {i} failed: {payload}")
        return payload

    def _send(self, i, message):
        try:
            self._pipes[i].send(message)
        except (BrokenPipeError, ConnectionError):
            self._receive(i)  # raises, naming the dead worker

    def _start(self, i, message):
        """Starts command ``message`` on sub-env i without waiting for it."""
        if self.backend == "processes":
            self._send(i, message)
            self._pending[i] = True
        else:
            cmd, arg = message
            arrays = (self._obs, self._rew, self._term, self._trunc, self._mask)
            self._pending[i] = self._pool.submit(_run, self._envs[i], i, cmd, arg, arrays)

    def _finish(self, i):
        """Waits for sub-env i's call in flight: its info."""
        call = self._pending.pop(i)
        if self.backend == "processes":
            return self._receive(i)
        try:
            return call.result()
        except Exception as e:
            raise RuntimeError(f"shm_traffic.VectorEnv: sub-env {i} failed: {type(e).__name__}: {e}") from e

    def _ready(self, among):
        """Sub-envs of ``among`` (with calls in flight) whose call has finished, waiting until one has."""
        if self.backend == "processes":
            pipes = {self._pipes[i]: i for i in among}
            return sorted(pipes[p] for p in mp.connection.wait(list(pipes)))
        done, _ = wait([self._pending[i] for i in among], return_when=FIRST_COMPLETED)
        return sorted(i for i in among if self._pending[i] in done)

    def _live(self, method, episode=True):
        """RuntimeError for ``method`` once closed or, when ``episode``, before the first reset."""
        if self._closed:
            raise RuntimeError(f"{method}() on a closed VectorEnv: make a new one")
        if episode and not self._started:
            raise RuntimeError(f"{method}() before reset(): call reset() or async_reset() first")

    def _dispatch(self, commands):
        """Runs command i on sub-env i, all at once; the infos in env order."""
        if self._pending:
            raise RuntimeError(f"shm_traffic.VectorEnv: sub-envs {sorted(self._pending)} have calls in flight "
                               "from send()/async_reset(): recv() them first")
        for i, message in enumerate(commands):
            self._start(i, message)
        # Every call is waited for even when one fails, so none is left in flight for the next.
        infos, failure = [], None
        for i in range(self.num_envs):
            if self._closed:  # a worker's failure closed the vector
                self._pending.clear()
                break
            try:
                infos.append(self._finish(i))
            except RuntimeError as e:
                failure = failure or e
        if failure is not None:
            raise failure
        return infos

    def _batched_infos(self, infos, ids):
        """Gymnasium's batched info over sub-envs ``ids`` (``infos`` in that order)."""
        out = {}
        for j, info in enumerate(infos):
            for k, v in info.items():
                if k not in out:
                    sample = np.asarray(v)
                    kind = sample.dtype if sample.dtype != object and sample.shape == () else object
                    out[k] = np.zeros(len(ids), dtype=kind)
                    out["_" + k] = np.zeros(len(ids), dtype=bool)
                out[k][j] = v
                out["_" + k][j] = True
        out["action_mask"] = self._mask[ids]
        out["_action_mask"] = np.ones(len(ids), dtype=bool)
        return out

    def _seeds(self, seed):
        return seed if isinstance(seed, (list, tuple)) else [None if seed is None else seed + i
                                                            for i in range(self.num_envs)]

    def reset(self, seed: Union[None, int, Sequence[Optional[int]]] = None,
              options: Optional[Dict[str, Any]] = None) -> Tuple[np.ndarray, Dict[str, Any]]:
        """Resets every sub-env: (observations (n, obs), batched info)."""
        self._live("reset", episode=False)
        infos = self._dispatch([("reset", s) for s in self._seeds(seed)])
        self._started = True
        self._ended[:] = False
        return self._obs.copy(), self._batched_infos(infos, np.arange(self.num_envs))

    def step(self, actions: Any) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, Dict[str, Any]]:
        """One step of every sub-env: batched (obs, rewards, terminated, truncated, info)."""
        self._live("step")
        actions = np.asarray(actions)
        if actions.shape != (self.num_envs,):
            raise ValueError(f"actions must have shape ({self.num_envs},), got {actions.shape}")
        infos = self._dispatch([self._command(i, actions[i]) for i in range(self.num_envs)])
        self._ended = self._term | self._trunc
        return (self._obs.copy(), self._rew.copy(), self._term.copy(), self._trunc.copy(),
                self._batched_infos(infos, np.arange(self.num_envs)))

    def _command(self, i, action):
        """Next-step autoreset: a sub-env whose episode ended resets, its action ignored."""
        return ("reset", None) if self._ended[i] else ("step", int(action))

    def async_reset(self, seed: Union[None, int, Sequence[Optional[int]]] = None) -> None:
        """Starts a reset of every sub-env (seeds as ``reset``) without waiting: ``recv()`` returns them."""
        self._live("async_reset", episode=False)
        if self._pending:
            raise RuntimeError(f"shm_traffic.VectorEnv: sub-envs {sorted(self._pending)} have calls in flight: "
                               "recv() them first")
        for i, s in enumerate(self._seeds(seed)):
            self._start(i, ("reset", s))
        self._started = True
        self._ended[:] = False

    def send(self, actions: Any, env_ids: Any) -> None:
        """Starts one step of each sub-env in ``env_ids`` with its action (next-step autoreset as
        ``step``) without waiting: ``recv()`` returns them."""
        self._live("send")
        actions, env_ids = np.atleast_1d(np.asarray(actions)), np.atleast_1d(np.asarray(env_ids))
        if actions.shape != env_ids.shape:
            raise ValueError(f"send: {actions.shape[0]} actions for {env_ids.shape[0]} env_ids")
        for a, i in zip(actions, env_ids):
            i = int(i)
            if not 0 <= i < self.num_envs:
                raise ValueError(f"send: env_id {i} is outside [0, {self.num_envs - 1}]")
            if i in self._pending:
                raise RuntimeError(f"send: sub-env {i} has a call in flight: recv() it first")
            self._start(i, self._command(i, a))

    def recv(self) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, Dict[str, Any]]:
        """The first ``batch_size`` sub-envs to finish their call (lowest id first when several have):
        (obs, rewards, terminated, truncated, info), each with one row per sub-env and
        ``info["env_id"]`` naming them."""
        self._live("recv", episode=False)  # before a reset nothing is in flight, which it says
        if len(self._pending) < self.batch_size:
            raise RuntimeError(f"recv: {len(self._pending)} calls in flight, fewer than batch_size="
                               f"{self.batch_size}: send() or async_reset() first")
        ids = []
        while len(ids) < self.batch_size:
            ids += self._ready([i for i in sorted(self._pending) if i not in ids])[:self.batch_size - len(ids)]
        ids.sort()
        infos = [self._finish(i) for i in ids]
        ids = np.array(ids)
        self._ended[ids] = self._term[ids] | self._trunc[ids]
        info = self._batched_infos(infos, ids)
        info["env_id"] = ids
        return self._obs[ids], self._rew[ids], self._term[ids], self._trunc[ids], info

    def action_masks(self) -> np.ndarray:
        """The current masks, (n, actions) int8."""
        self._live("action_masks")
        return self._mask.copy()

    def close(self, **kwargs: Any) -> None:
        """Ends every sub-env (and its worker); closing again does nothing."""
        if getattr(self, "_closed", True):
            return
        self._closed = True
        if HAVE_GYMNASIUM:
            super().close(**kwargs)
        if self.backend == "threads":
            if hasattr(self, "_pool"):
                self._pool.shutdown(wait=True)
            for env in self._envs:
                env.close()
            return
        for pipe, proc in zip(self._pipes, self._procs):
            try:
                if proc.is_alive():
                    pipe.send(("close", None))
            except (BrokenPipeError, ConnectionError, OSError):
                pass
        for proc in self._procs:
            proc.join(timeout=10)
            if proc.is_alive():
                proc.terminate()
                proc.join()
        for pipe in self._pipes:
            pipe.close()
        del self._obs, self._rew, self._term, self._trunc, self._mask
        for m in self._shms:
            m.close()
            m.unlink()

    def __del__(self):
        self.close()
