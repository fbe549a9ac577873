"""VectorEnv against Gymnasium's vector API: batched arrays, next-step autoreset, batched info with
"_key" masks; live SUMO in worker processes, recorded traffic in threads; a dead worker is one clear
error. And EnvPool's asynchronous send/recv: each sub-env flies the trajectory it would alone."""
import os
import signal
import unittest

import numpy as np

import shm_traffic
from small import SMALL


def first_allowed(masks):
    return np.array([int(np.flatnonzero(m)[0]) for m in masks])


class Vector(unittest.TestCase):
    def test_batches_and_next_step_autoreset(self):
        venv = shm_traffic.VectorEnv(2, **dict(SMALL, env__max_steps=3))
        try:
            obs, info = venv.reset(seed=10)
            self.assertEqual(obs.shape, (2,) + venv.single_observation_space.shape)
            self.assertEqual(obs.dtype, np.float32)
            self.assertEqual(info["action_mask"].shape, (2, 5))
            single = shm_traffic.BridgeInspectionEnv(**dict(SMALL, env__max_steps=3))
            solo, _ = single.reset(seed=11)  # sub-env 1 is seeded with seed + 1
            np.testing.assert_array_equal(obs[1], solo)
            single.close()
            for _ in range(3):
                obs, rew, term, trunc, info = venv.step(first_allowed(info["action_mask"]))
            self.assertTrue(trunc.all())
            self.assertTrue(info["_episode"].all())
            self.assertEqual(info["episode"][0]["steps"], 3)
            obs2, rew2, term2, trunc2, info2 = venv.step(np.zeros(2, dtype=np.int64))  # the reset step
            np.testing.assert_array_equal(rew2, 0.0)
            self.assertFalse(trunc2.any() or term2.any())
            self.assertNotIn("episode", info2)
            self.assertTrue(np.all((obs2 >= 0) & (obs2 <= 1)))
        finally:
            venv.close()

    def test_live_sumo_runs_one_simulation_per_worker(self):
        venv = shm_traffic.VectorEnv(2, density="low", camera__frame_px=64, env__max_steps=5, traffic__warmup_s=10)
        try:
            self.assertEqual(venv.backend, "processes")
            obs, info = venv.reset(seed=1)
            for _ in range(5):
                obs, rew, term, trunc, info = venv.step(first_allowed(info["action_mask"]))
            self.assertTrue(trunc.all())
            self.assertTrue(np.all(info["episode"][0]["completion_time_s"] > 0))
        finally:
            venv.close()

    def test_a_dead_worker_is_one_error(self):
        venv = shm_traffic.VectorEnv(2, backend="processes", **SMALL)
        _, info = venv.reset(seed=0)
        os.kill(venv._procs[1].pid, signal.SIGKILL)
        venv._procs[1].join()
        with self.assertRaisesRegex(RuntimeError, r"worker 1 \(pid \d+\) died with exit code -9"):
            venv.step(first_allowed(info["action_mask"]))
        venv.close()

    def test_threads_step_recorded_traffic_as_single_envs_do(self):
        kw = dict(SMALL, traffic_mode="recorded", env__max_steps=4)
        venv = shm_traffic.VectorEnv(2, **kw)
        singles = [shm_traffic.BridgeInspectionEnv(**kw) for _ in range(2)]
        try:
            self.assertEqual(venv.backend, "threads")
            obs, info = venv.reset(seed=5)
            solo = [env.reset(seed=5 + i) for i, env in enumerate(singles)]
            ended = [False, False]
            for step in range(9):  # two whole episodes each, with the autoreset steps between
                np.testing.assert_array_equal(obs, np.stack([o for o, _ in solo]))
                np.testing.assert_array_equal(info["action_mask"], np.stack([i["action_mask"] for _, i in solo]))
                actions = first_allowed(info["action_mask"])
                obs, rew, term, trunc, info = venv.step(actions)
                for i, env in enumerate(singles):
                    if ended[i]:
                        solo[i] = env.reset()
                        self.assertEqual(rew[i], 0.0)
                        ended[i] = False
                    else:
                        o, r, te, tr, inf = env.step(int(actions[i]))
                        solo[i] = (o, inf)
                        self.assertEqual(rew[i], r)
                        ended[i] = te or tr
                        self.assertEqual(bool(trunc[i] or term[i]), ended[i])
        finally:
            venv.close()
            for env in singles:
                env.close()

    def test_send_and_recv_step_each_sub_env_as_alone(self):
        kw = dict(SMALL, traffic_mode="continuing", env__max_steps=4)  # no SUMO: threads
        venv = shm_traffic.VectorEnv(2, batch_size=1, **kw)
        singles = [shm_traffic.BridgeInspectionEnv(**kw) for _ in range(2)]
        try:
            venv.async_reset(seed=5)
            solo = [env.reset(seed=5 + i) for i, env in enumerate(singles)]
            ended, steps = [False, False], [0, 0]
            for _ in range(400):  # which sub-env finishes first is the scheduler's choice
                if min(steps) >= 5:
                    break
                obs, rew, term, trunc, info = venv.recv()
                self.assertEqual(obs.shape, (1,) + venv.single_observation_space.shape)
                self.assertEqual(info["env_id"].shape, (1,))
                i = int(info["env_id"][0])
                np.testing.assert_array_equal(obs[0], solo[i][0])
                np.testing.assert_array_equal(info["action_mask"][0], solo[i][1]["action_mask"])
                self.assertEqual(bool(term[0] or trunc[0]), ended[i])
                action = first_allowed(info["action_mask"])
                venv.send(action, info["env_id"])
                if ended[i]:
                    solo[i], ended[i] = singles[i].reset(), False
                else:
                    o, r, te, tr, inf = singles[i].step(int(action[0]))
                    solo[i], ended[i] = (o, inf), te or tr
                    steps[i] += 1
            self.assertTrue(all(n >= 5 for n in steps), steps)  # both sub-envs went through an episode end
            with self.assertRaisesRegex(RuntimeError, "in flight"):
                venv.step(np.zeros(2, dtype=np.int64))
            pending = sorted(venv._pending)
            with self.assertRaisesRegex(RuntimeError, "in flight"):
                venv.send([0], [pending[0]])
        finally:
            venv.close()
            for env in singles:
                env.close()

    def test_recv_returns_a_whole_batch_from_worker_processes(self):
        venv = shm_traffic.VectorEnv(2, batch_size=2, backend="processes", **SMALL)
        try:
            with self.assertRaisesRegex(RuntimeError, "fewer than batch_size=2"):
                venv.recv()
            venv.async_reset(seed=3)
            obs, rew, term, trunc, info = venv.recv()
            np.testing.assert_array_equal(info["env_id"], [0, 1])
            lockstep = shm_traffic.VectorEnv(2, **dict(SMALL, traffic_mode="continuing"))
            lock, _ = lockstep.reset(seed=3)
            lockstep.close()
            np.testing.assert_array_equal(obs, lock)
            venv.send(first_allowed(info["action_mask"]), info["env_id"])
            obs, rew, term, trunc, info = venv.recv()
            self.assertEqual(obs.shape[0], 2)
            self.assertTrue(info["_action_mask"].all())
        finally:
            venv.close()
        with self.assertRaisesRegex(ValueError, "batch_size=3"):
            shm_traffic.VectorEnv(2, batch_size=3, **SMALL)

    def test_the_backend_follows_the_traffic(self):
        self.assertFalse(shm_traffic.vector.needs_sumo(dict(traffic_mode="recorded", density="high")))
        self.assertTrue(shm_traffic.vector.needs_sumo(dict(SMALL)))  # per-episode: SUMO reads the net at reset
        self.assertTrue(shm_traffic.vector.needs_sumo(dict(traffic_mode="continuing", density="high")))
        self.assertFalse(shm_traffic.vector.needs_sumo(dict(SMALL, traffic_mode="continuing")))
        with self.assertRaisesRegex(ValueError, "backend='threads'.*per-episode"):
            shm_traffic.VectorEnv(2, backend="threads", **SMALL)
        with self.assertRaisesRegex(ValueError, "backend='fibres'"):
            shm_traffic.VectorEnv(2, backend="fibres", **SMALL)

    def test_bad_settings_fail_in_the_caller(self):
        with self.assertRaisesRegex(ValueError, "cracks.count"):
            shm_traffic.VectorEnv(2, cracks=-1, **SMALL)

    def test_calls_out_of_order_are_runtime_errors(self):
        for backend, kw in (("threads", dict(SMALL, traffic_mode="continuing")), ("processes", SMALL)):
            venv = shm_traffic.VectorEnv(2, backend=backend, **kw)
            for name, call in (("step", lambda: venv.step(np.zeros(2, dtype=int))),
                               ("send", lambda: venv.send([0], [0])), ("action_masks", venv.action_masks)):
                with self.assertRaisesRegex(RuntimeError, rf"{name}\(\) before reset\(\)"):
                    call()
            obs, _ = venv.reset(seed=0)  # nothing was left in flight by the refused calls
            self.assertEqual(obs.shape[0], 2)
            venv.close()
            for name, call in (("reset", venv.reset), ("step", lambda: venv.step(np.zeros(2, dtype=int))),
                               ("async_reset", venv.async_reset), ("recv", venv.recv)):
                with self.assertRaisesRegex(RuntimeError, rf"{name}\(\) on a closed VectorEnv"):
                    call()
            venv.close()


if __name__ == "__main__":
    unittest.main()
