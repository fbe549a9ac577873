#!/usr/bin/python3
"""Re-measures the Python package's speed figures (run under nice on a quiet machine):

  1. binding overhead: BridgeInspectionEnv steps/s from Python against the same C++ env stepped in
     C++ alone (same settings, same uniform valid actions, one process);
  2. VectorEnv(2) steps/s against one env (recorded traffic steps in threads, live SUMO in worker
     processes: 2 cores give at most 2x);
  3. examples/torch_ppo.py against the C++ trainer (shm_traffic.train): steps/s and the mean
     training-episode reward after the same number of steps.

  PYTHONPATH=build/python nice /usr/bin/python3 examples/measure_python.py [--steps N] [--train-steps N]

Prints one JSON object per figure (name, value, unit, and what it was compared with).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

import shm_traffic


def emit(name, value, unit, **extra):
    print(json.dumps(dict(name=name, value=round(value, 3), unit=unit, **extra)), flush=True)


def python_steps(env, steps, seed):
    rng = np.random.default_rng(seed)
    obs, info = env.reset(seed=seed)
    t0 = time.perf_counter()
    for _ in range(steps):
        a = int(rng.choice(np.flatnonzero(info["action_mask"])))
        obs, r, term, trunc, info = env.step(a)
        if term or trunc:
            obs, info = env.reset()
    return time.perf_counter() - t0


def vector_steps(venv, steps, seed):
    rng = np.random.default_rng(seed)
    obs, info = venv.reset(seed=seed)
    t0 = time.perf_counter()
    for _ in range(steps):
        acts = [int(rng.choice(np.flatnonzero(m))) for m in info["action_mask"]]
        obs, r, term, trunc, info = venv.step(np.array(acts))
    return time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=2000, help="env steps per speed figure")
    ap.add_argument("--train-steps", type=int, default=6144, help="steps of each PPO run (whole rollouts of 3072)")
    ap.add_argument("--density", default="high")
    ap.add_argument("--traffic-mode", default="recorded")
    args = ap.parse_args()
    shm_traffic.set_image_threads(1)
    kw = dict(density=args.density, traffic_mode=args.traffic_mode)

    env = shm_traffic.BridgeInspectionEnv(**kw)
    python_steps(env, 200, 0)  # warm caches and the recording's first pass
    t_cpp = env._core.run_steps(args.steps, 1)
    t_py = python_steps(env, args.steps, 1)
    env.close()
    emit("python_env_steps_per_s", args.steps / t_py, "steps/s", cpp_steps_per_s=round(args.steps / t_cpp, 1),
         overhead_pct=round(100 * (t_py / t_cpp - 1), 1), density=args.density, traffic=args.traffic_mode)

    one = shm_traffic.VectorEnv(1, **kw)
    two = shm_traffic.VectorEnv(2, **kw)
    vector_steps(one, 100, 0), vector_steps(two, 100, 0)
    t1 = vector_steps(one, args.steps, 2)
    t2 = vector_steps(two, args.steps, 2)
    one.close(), two.close()
    emit("vector_env_2_speedup", (2 * args.steps / t2) / (args.steps / t1), "x",
         one_env_steps_per_s=round(args.steps / t1, 1), two_envs_steps_per_s=round(2 * args.steps / t2, 1),
         cores=os.cpu_count(), backend=two.backend)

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
