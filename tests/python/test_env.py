"""BridgeInspectionEnv against Gymnasium's Env contract (gymnasium.farama.org, Env API):
reset(seed, options) -> (obs, info), step -> (obs, reward, terminated, truncated, info), the same
seed replays the same episode, observations lie in observation_space, masks are int8 per action."""
import os
import tempfile
import unittest

import numpy as np

import shm_traffic
from shm_traffic.env import settings_keywords
from small import SMALL


def rollout(env, seed, steps=15):
    obs, info = env.reset(seed=seed)
    out = [obs.copy()]
    rng = np.random.default_rng(0)
    for _ in range(steps):
        a = int(rng.choice(np.flatnonzero(info["action_mask"])))
        obs, r, term, trunc, info = env.step(a)
        out += [obs.copy(), r]
        if term or trunc:
            break
    return out


class EnvContract(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.env = shm_traffic.BridgeInspectionEnv(render_mode="rgb_array", **SMALL)

    @classmethod
    def tearDownClass(cls):
        cls.env.close()

    def test_spaces(self):
        space = self.env.observation_space
        self.assertEqual(space.dtype, np.float32)
        self.assertEqual(len(space.shape), 1)
        self.assertTrue(np.all(space.low == 0.0) and np.all(space.high == 1.0))
        self.assertEqual(self.env.action_space.n, 5)

    def test_reset_and_step_types(self):
        obs, info = self.env.reset(seed=1, options=None)
        self.assertIsInstance(obs, np.ndarray)
        self.assertEqual(obs.dtype, np.float32)
        self.assertEqual(obs.shape, self.env.observation_space.shape)
        self.assertTrue(self.env.observation_space.contains(obs))
        self.assertIsInstance(info, dict)
        mask = info["action_mask"]
        self.assertEqual((mask.dtype, mask.shape), (np.int8, (5,)))
        self.assertTrue(set(np.unique(mask)) <= {0, 1} and mask.sum() >= 1)
        a = self.env.action_space.sample(mask=mask)
        self.assertEqual(mask[a], 1)
        obs, reward, terminated, truncated, info = self.env.step(a)
        self.assertEqual(obs.dtype, np.float32)
        self.assertTrue(self.env.observation_space.contains(obs))
        self.assertIsInstance(reward, float)
        self.assertIsInstance(terminated, bool)
        self.assertIsInstance(truncated, bool)
        self.assertIn("action_mask", info)

    def test_observation_owns_its_memory(self):
        obs, _ = self.env.reset(seed=2)
        kept = obs.copy()
        self.env.step(int(np.flatnonzero(self.env.action_masks())[0]))
        np.testing.assert_array_equal(obs, kept)  # a later step does not write into an earlier observation

    def test_same_seed_same_episode(self):
        a, b = rollout(self.env, 7), rollout(self.env, 7)
        self.assertEqual(len(a), len(b))
        for x, y in zip(a, b):
            np.testing.assert_array_equal(x, y)
        self.env.reset(seed=7)
        frame7 = self.env.render()
        self.env.reset(seed=8)
        self.assertFalse(np.array_equal(frame7, self.env.render()))  # another seed, another deck

    def test_unseeded_reset_continues_the_seeded_stream(self):
        self.env.reset(seed=3)
        self.env.reset()
        first = self.env.render()
        self.env.reset(seed=3)
        self.env.reset()
        np.testing.assert_array_equal(first, self.env.render())

    def test_render_is_an_rgb_frame(self):
        self.env.reset(seed=4)
        frame = self.env.render()
        self.assertEqual((frame.dtype, frame.ndim, frame.shape[2]), (np.uint8, 3, 3))
        self.assertEqual(frame.shape[:2], (64, 64))
        quiet = shm_traffic.BridgeInspectionEnv(**SMALL)
        quiet.reset(seed=4)
        self.assertIsNone(quiet.render())
        quiet.close()

    def test_masked_action_is_refused(self):
        _, info = self.env.reset(seed=5)
        banned = np.flatnonzero(info["action_mask"] == 0)
        self.assertGreater(banned.size, 0)  # at the base corner two moves leave the deck
        _, _, _, _, info = self.env.step(int(banned[0]))
        self.assertEqual(info["refused"], 1.0)  # held its cell (rules.hpp: refuseAction)
        with self.assertRaises(ValueError):
            self.env.step(7)

    def test_final_step_carries_the_episode_metrics(self):
        _, info = self.env.reset(seed=6)
        for step in range(1000):
            obs, r, term, trunc, info = self.env.step(int(np.flatnonzero(info["action_mask"])[0]))
            if term or trunc:
                break
            self.assertNotIn("episode", info)
        self.assertTrue(trunc)  # 40 steps cannot survey the deck
        self.assertEqual(info["episode"]["steps"], 40)
        self.assertIn("completion_time_s", info["episode"])
        with self.assertRaises(RuntimeError):
            self.env.step(0)


class EnvArguments(unittest.TestCase):
    def test_bad_values_are_named(self):
        with self.assertRaisesRegex(ValueError, "traffic.incidents"):
            shm_traffic.BridgeInspectionEnv(incidents=-1, **SMALL)
        with self.assertRaisesRegex(ValueError, "density"):
            shm_traffic.BridgeInspectionEnv(density="rush", **SMALL)
        with self.assertRaisesRegex(ValueError, "cracks.count"):
            shm_traffic.BridgeInspectionEnv(cracks=-3, **SMALL)
        with self.assertRaisesRegex(ValueError, "max_steps"):
            shm_traffic.BridgeInspectionEnv(env__max_stepz=3, traffic__backend="none")

    def test_a_huge_value_is_quoted_cut(self):
        huge = "x" * 50_000_000
        for kw, key in ((dict(density=huge), "density="), (dict(env__max_steps=huge), "env.max_steps = ")):
            with self.assertRaises(ValueError) as e:
                shm_traffic.BridgeInspectionEnv(**dict(SMALL, **kw))
            self.assertIn(key, str(e.exception))
            self.assertLess(len(str(e.exception)), 500)

    def test_the_run_spec_is_the_c_plus_plus_one(self):
        spec = {s["keyword"]: s for s in shm_traffic._core.run_settings()}
        self.assertEqual(spec["density"]["key"], "traffic.density")
        self.assertEqual(spec["density"]["flag"], "--density")
        self.assertEqual(spec["incidents"]["default"], "0")
        self.assertIn("none|low|medium|high|jam", spec["density"]["help"])
        self.assertEqual(settings_keywords(density="jam", incidents=2, cars=None), [("density", "jam"), ("incidents", "2")])

    def test_a_near_miss_of_a_setting_is_named(self):
        with self.assertRaisesRegex(ValueError, "did you mean 'density'"):
            shm_traffic.BridgeInspectionEnv(densty="jam", **SMALL)
        env = shm_traffic.BridgeInspectionEnv(density="jam", incidents=2, **SMALL)  # both reach the config
        env.close()

    def test_settings_reach_the_env(self):
        env = shm_traffic.BridgeInspectionEnv(cracks=0, env__max_steps=2, traffic__backend="none", camera__frame_px=64)
        env.reset(seed=0)
        env.step(int(np.flatnonzero(env.action_masks())[0]))
        _, _, _, trunc, info = env.step(int(np.flatnonzero(env.action_masks())[0]))
        self.assertTrue(trunc)
        self.assertEqual(info["episode"]["cracks_total"], 0)
        env.close()

    def test_a_config_that_is_no_file_is_refused_at_once(self):
        d = tempfile.mkdtemp()
        fifo = os.path.join(d, "config.yaml")
        os.mkfifo(fifo)  # no writer: reading it would never return
        try:
            for config, why in ((fifo, "a FIFO"), ("/dev/zero", "a character device"), (d, "a directory")):
                with self.assertRaisesRegex(ValueError, "config: cannot read .*" + why):
                    shm_traffic.BridgeInspectionEnv(config=config, **SMALL)
        finally:
            os.remove(fifo)
            os.rmdir(d)

    def test_gymnasium_when_installed(self):
        if not shm_traffic.HAVE_GYMNASIUM:
            self.skipTest("gymnasium is not installed")
        import gymnasium
        env = gymnasium.make("shm_traffic/BridgeInspection-v0", **SMALL)
        self.assertIsInstance(env.unwrapped, gymnasium.Env)
        env.close()


class CallOrder(unittest.TestCase):
    """Calls before the first reset() and after close() are RuntimeErrors, never a crash."""

    def test_episode_calls_before_reset(self):
        env = shm_traffic.BridgeInspectionEnv(render_mode="rgb_array", **SMALL)
        for call in (env.action_masks, env.metrics, env.render, lambda: env.step(0)):
            with self.assertRaisesRegex(RuntimeError, r"before reset\(\): call reset\(\) first"):
                call()
        self.assertEqual(env.deck["grid_cols"], 8)  # what the env is needs no episode
        env.reset(seed=0)
        self.assertEqual(env.action_masks().shape, (5,))
        env.close()

    def test_core_calls_before_reset(self):
        core = shm_traffic._core.CoreEnv("", "", settings_keywords(**SMALL), "per-episode", 1)
        for call in (core.action_mask, core.metrics, core.frame, lambda: core.step(0)):
            with self.assertRaisesRegex(RuntimeError, "before reset"):
                call()
        core.reset(1)
        with self.assertRaisesRegex(ValueError, "action 9 is outside"):
            core.replay([1], [0, 9])

    def test_every_call_after_close(self):
        env = shm_traffic.BridgeInspectionEnv(render_mode="rgb_array", **SMALL)
        env.reset(seed=0)
        env.close()
        for call in (env.reset, env.action_masks, env.metrics, env.render, lambda: env.step(0), lambda: env.deck):
            with self.assertRaisesRegex(RuntimeError, "closed BridgeInspectionEnv"):
                call()
        env.close()  # closing again is no error

    def test_a_policy_given_a_mask_with_no_action(self):
        policy = shm_traffic.load_policy()
        n_obs, _ = shm_traffic._core.space_sizes("", [])
        obs = np.zeros(n_obs, dtype=np.float32)
        with self.assertRaisesRegex(ValueError, "has no valid action"):
            policy.act(obs, np.zeros(5, dtype=np.int8))
        with self.assertRaisesRegex(ValueError, "observation of 3 values"):
            policy.act(np.zeros(3, dtype=np.float32), np.ones(5, dtype=np.int8))
        # A strided view is copied before it is read.
        self.assertIn(policy.act(obs, np.ones(10, dtype=np.int8)[::2]), range(5))


if __name__ == "__main__":
    unittest.main()
