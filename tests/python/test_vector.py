"""VectorEnv against Gymnasium's vector API: batched arrays, next-step autoreset, batched info with
"_key" masks; live SUMO in worker processes; a dead worker is one clear error."""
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
            obs, info = venv.reset(seed=1)
            for _ in range(5):
                obs, rew, term, trunc, info = venv.step(first_allowed(info["action_mask"]))
            self.assertTrue(trunc.all())
            self.assertTrue(np.all(info["episode"][0]["completion_time_s"] > 0))
        finally:
            venv.close()

    def test_a_dead_worker_is_one_error(self):
        venv = shm_traffic.VectorEnv(2, **SMALL)
        _, info = venv.reset(seed=0)
        os.kill(venv._procs[1].pid, signal.SIGKILL)
        venv._procs[1].join()
        with self.assertRaisesRegex(RuntimeError, r"worker 1 \(pid \d+\) died with exit code -9"):
            venv.step(first_allowed(info["action_mask"]))
        venv.close()

    def test_bad_settings_fail_in_the_caller(self):
        with self.assertRaisesRegex(ValueError, "cracks.count"):
            shm_traffic.VectorEnv(2, cracks=-1, **SMALL)


if __name__ == "__main__":
    unittest.main()
