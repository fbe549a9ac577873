#!/usr/bin/python3
"""Re-measures the Python package's speed figures (run under nice on a quiet machine):

  1. binding overhead: BridgeInspectionEnv steps/s from Python against the same C++ env flying the
     same trajectory (the episode seeds and actions the Python loop used) in C++ alone; both sides
     interleaved over several repeats, the median ratio reported. The Python loop's own choice of
     actions is outside the binding and outside its clock;
  2. VectorEnv(2) steps/s against one env (recorded traffic steps in threads, live SUMO in worker
     processes: 2 cores give at most 2x), lockstep (step) and asynchronous (send/recv, batch_size 1),
     the median of interleaved repeats, next to what the machine gives C++ alone: two envs replaying
     their trajectories in two threads against one;
  3. examples/torch_ppo.py against the C++ trainer (shm_traffic.train): steps/s and the mean
     training-episode reward after the same number of steps.
  4. traffic run ahead (traffic.run_ahead): BridgeInspectionEnv steps/s with live SUMO (continuing
     traffic: warm-up paid once per env) with SUMO stepping ahead in its own thread and without,
     interleaved over the repeats on the same seeds and actions, and their median ratio.

  PYTHONPATH=build/python nice /usr/bin/python3 examples/measure_python.py [--steps N] [--repeats N]
      [--train-steps N] [--no-training] [--live-steps N] [--only-live]

Prints one JSON object per figure (name, value, unit, and what it was compared with).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import shm_traffic


def emit(name, value, unit, **extra):
    print(json.dumps(dict(name=name, value=round(value, 3), unit=unit, **extra)), flush=True)


def core_seed(seed):
    """The C++ episode seed of reset(seed=seed): the env draws it from a generator seeded so."""
    return int(np.random.default_rng(seed).integers(0, 2**63))


def python_steps(env, steps, seed):
    """Uniform valid actions from Python: (seconds inside reset/step, seconds of the whole loop with
    its action choice, episode seeds, actions)."""
    rng = np.random.default_rng(seed)
    seeds, actions, clock = [seed], [], 0.0
    obs, info = env.reset(seed=seed)
    start = time.perf_counter()
    for _ in range(steps):
        a = int(rng.choice(np.flatnonzero(info["action_mask"])))
        actions.append(a)
        t0 = time.perf_counter()
        obs, r, term, trunc, info = env.step(a)
        if term or trunc:
            seeds.append(seeds[-1] + 1)
            obs, info = env.reset(seed=seeds[-1])
        clock += time.perf_counter() - t0
    return clock, time.perf_counter() - start, [core_seed(s) for s in seeds], actions


def vector_steps(venv, steps, seed):
    rng = np.random.default_rng(seed)
    obs, info = venv.reset(seed=seed)
    t0 = time.perf_counter()
    for _ in range(steps):
        acts = [int(rng.choice(np.flatnonzero(m))) for m in info["action_mask"]]
        obs, r, term, trunc, info = venv.step(np.array(acts))
    return time.perf_counter() - t0


def async_steps(venv, steps, seed):
    """``steps`` env steps through send/recv: each recv returns the first sub-env done."""
    rng = np.random.default_rng(seed)
    venv.async_reset(seed=seed)
    t0 = time.perf_counter()
    for _ in range(steps):
        obs, r, term, trunc, info = venv.recv()
        venv.send(np.array([int(rng.choice(np.flatnonzero(m))) for m in info["action_mask"]]), info["env_id"])
    elapsed = time.perf_counter() - t0
    for _ in range(venv.num_envs // venv.batch_size):
        venv.recv()  # after a send every sub-env has a call in flight: collected outside the clock
    return elapsed


def live_run_ahead(args):
    """Figure 4: one libsumo per process, so each repeat makes and closes one env per mode."""
    per_s = {"on": [], "off": []}
    ratios = []
    for rep in range(args.repeats):
        seconds = {}
        for mode in ("off", "on"):
            env = shm_traffic.BridgeInspectionEnv(density=args.density, traffic_mode="continuing",
                                                  traffic__run_ahead=mode)
            seconds[mode] = python_steps(env, args.live_steps, 11 + rep)[0]
            env.close()
            per_s[mode].append(args.live_steps / seconds[mode])
        ratios.append(seconds["off"] / seconds["on"])
    emit("python_live_env_steps_per_s", float(np.median(per_s["off"])), "steps/s", density=args.density,
         traffic="continuing", run_ahead="off", repeats=args.repeats, steps=args.live_steps)
    emit("python_live_env_steps_per_s_run_ahead", float(np.median(per_s["on"])), "steps/s", density=args.density,
         traffic="continuing", run_ahead="on", repeats=args.repeats, steps=args.live_steps)
    emit("python_run_ahead_speedup", float(np.median(ratios)), "ratio", target_min=1.4,
         what="run-ahead steps/s over sequential, median of the ratio within each repeat")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=2000, help="env steps per speed figure")
    ap.add_argument("--repeats", type=int, default=5, help="interleaved Python / C++ repeats of the binding figure")
    ap.add_argument("--train-steps", type=int, default=6144, help="steps of each PPO run (whole rollouts of 3072)")
    ap.add_argument("--no-training", action="store_true", help="leave out figure 3 (the two PPO runs)")
    ap.add_argument("--density", default="high")
    ap.add_argument("--traffic-mode", default="recorded")
    ap.add_argument("--live-steps", type=int, default=1000, help="env steps per run of figure 4 (live SUMO)")
    ap.add_argument("--only-live", action="store_true", help="figure 4 alone")
    args = ap.parse_args()
    shm_traffic.set_image_threads(1)
    live_run_ahead(args)
    if args.only_live:
        return
    kw = dict(density=args.density, traffic_mode=args.traffic_mode)

    env = shm_traffic.BridgeInspectionEnv(**kw)
    python_steps(env, 200, 0)  # warm caches and the recording's first pass
    ratios, loop_ratios, t_pys, t_cpps = [], [], [], []
    for rep in range(args.repeats):
        t_py, t_loop, seeds, actions = python_steps(env, args.steps, 1 + 1000 * rep)
        after_python = env.metrics()
        t_cpp = env._core.replay(seeds, actions)
        if env.metrics() != after_python:
            raise SystemExit("measure_python.py: the C++ replay did not fly the Python loop's trajectory")
        ratios.append(t_py / t_cpp), loop_ratios.append(t_loop / t_cpp), t_pys.append(t_py), t_cpps.append(t_cpp)
    # What the machine gives two envs without Python: C++ alone, two trajectories in two threads
    # (the C++ step releases the GIL) against one of them alone.
    other = shm_traffic.BridgeInspectionEnv(**kw)
    python_steps(other, 200, 0)
    trajectories = [python_steps(e, args.steps, 7 + i)[2:] for i, e in enumerate((env, other))]
    ceilings = []
    for rep in range(args.repeats):
        t_one = env._core.replay(*trajectories[0])
        with ThreadPoolExecutor(2) as pool:
            t0 = time.perf_counter()
            list(pool.map(lambda p: p[0]._core.replay(*p[1]), zip((env, other), trajectories)))
            t_two = time.perf_counter() - t0
        ceilings.append(2 * t_one / t_two)
    env.close(), other.close()
    t_py, t_cpp = float(np.median(t_pys)), float(np.median(t_cpps))
    emit("python_env_steps_per_s", args.steps / t_py, "steps/s", cpp_steps_per_s=round(args.steps / t_cpp, 1),
         overhead_pct=round(100 * (float(np.median(ratios)) - 1), 1),
         loop_overhead_pct=round(100 * (float(np.median(loop_ratios)) - 1), 1), repeats=args.repeats,
         density=args.density, traffic=args.traffic_mode)

    one = shm_traffic.VectorEnv(1, **kw)
    two = shm_traffic.VectorEnv(2, **kw)
    pool = shm_traffic.VectorEnv(2, batch_size=1, **kw)
    vector_steps(one, 100, 0), vector_steps(two, 100, 0), async_steps(pool, 200, 0)
    speedups, async_speedups, t1s, t2s, tas = [], [], [], [], []
    for rep in range(args.repeats):
        t1 = vector_steps(one, args.steps, 2 + rep)
        t2 = vector_steps(two, args.steps, 2 + rep)
        ta = async_steps(pool, 2 * args.steps, 2 + rep)
        speedups.append(2 * t1 / t2), async_speedups.append(2 * t1 / ta), t1s.append(t1), t2s.append(t2), tas.append(ta)
    one.close(), two.close(), pool.close()
    t1, t2, ta = float(np.median(t1s)), float(np.median(t2s)), float(np.median(tas))
    emit("vector_env_2_speedup", float(np.median(speedups)), "x", one_env_steps_per_s=round(args.steps / t1, 1),
         two_envs_steps_per_s=round(2 * args.steps / t2, 1), repeats=args.repeats, cores=os.cpu_count(),
         backend=two.backend, api="step (lockstep)")
    emit("vector_env_2_async_speedup", float(np.median(async_speedups)), "x",
         one_env_steps_per_s=round(args.steps / t1, 1), two_envs_steps_per_s=round(2 * args.steps / ta, 1),
         repeats=args.repeats, cores=os.cpu_count(), backend=pool.backend, api="send/recv, batch_size=1")
    emit("cpp_2_threads_speedup", float(np.median(ceilings)), "x", repeats=args.repeats,
         what="two C++ envs in two threads against one, no Python: the reference for vector_env_2_speedup")

    if args.no_training:
        return
    logs = []
    with tempfile.TemporaryDirectory() as out:
        shm_traffic.train(args.train_steps, out, eval_episodes=0, callback=logs.append, density=args.density,
                          traffic_mode=args.traffic_mode)
    # Per-update figures of rollout and optimisation, as torch_ppo.py counts (env set-up left out).
    steps_done = logs[-1]["steps"]
    t_train = sum((b["steps"] - a) / b["steps_per_second"] for a, b in zip([0] + [l["steps"] for l in logs], logs))
    last = logs[-1]
    torch_run = subprocess.run([sys.executable, os.path.join(os.path.dirname(__file__), "torch_ppo.py"),
                                "--steps", str(args.train_steps), "--density", args.density,
                                "--traffic-mode", args.traffic_mode], capture_output=True, text=True, check=True)
    torch_fig = json.loads(torch_run.stdout.strip().splitlines()[-1])
    emit("torch_ppo_steps_per_s", torch_fig["steps_per_second"], "steps/s",
         cpp_trainer_steps_per_s=round(steps_done / t_train, 1), steps=args.train_steps)
    emit("torch_ppo_mean_reward", torch_fig["mean_reward"], "reward", cpp_trainer_mean_reward=last.get("mean_reward"),
         steps=args.train_steps, episodes=torch_fig["episodes"])


if __name__ == "__main__":
    main()
