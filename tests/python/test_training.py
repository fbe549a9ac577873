"""train() runs the C++ PPO and writes shm_train's files; load_policy() flies the result or the
shipped policy, always within the action mask."""
import os
import tempfile
import unittest

import numpy as np

import shm_traffic
from small import SMALL

TINY_PPO = dict(ppo__hidden=[16], ppo__buffer=64, ppo__minibatch=32, ppo__epochs=1)


class Training(unittest.TestCase):
    def test_train_then_fly_the_policy(self):
        logs = []
        with tempfile.TemporaryDirectory() as out:
            res = shm_traffic.train(128, out, eval_episodes=1, callback=logs.append, **SMALL, **TINY_PPO)
            self.assertEqual((res["steps"], res["updates"]), (128, 2))
            self.assertEqual([log["update"] for log in logs], [1, 2])
            for name in ("policy.shmnn", "checkpoint.shmnn", "learning_curve.csv"):
                self.assertTrue(os.path.exists(os.path.join(out, name)), name)
            env = shm_traffic.BridgeInspectionEnv(**SMALL, **TINY_PPO)
            policy = shm_traffic.load_policy(res["policy_path"], env=env)
            obs, info = env.reset(seed=0)
            for _ in range(10):
                a = policy.act(obs, info["action_mask"])
                self.assertEqual(info["action_mask"][a], 1)
                obs, _, _, _, info = env.step(a)
            env.close()

    def test_callback_stops_training(self):
        with tempfile.TemporaryDirectory() as out:
            res = shm_traffic.train(640, out, eval_episodes=0, callback=lambda log: False, **SMALL, **TINY_PPO)
            self.assertTrue(res["stopped"])
            self.assertEqual(res["updates"], 1)

    def test_shipped_policy_and_a_wrong_architecture(self):
        env = shm_traffic.BridgeInspectionEnv(**SMALL)
        policy = shm_traffic.load_policy(env=env)
        obs, info = env.reset(seed=0)
        self.assertEqual(info["action_mask"][policy(obs, info["action_mask"])], 1)
        narrow = shm_traffic.BridgeInspectionEnv(**SMALL, ppo__hidden=[16])
        with self.assertRaises(ValueError):
            shm_traffic.load_policy(env=narrow)
        env.close()
        narrow.close()


if __name__ == "__main__":
    unittest.main()
