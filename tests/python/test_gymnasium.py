"""The Gymnasium path, against the real Gymnasium (../shared/vendor/python, put on PYTHONPATH by
CMakeLists.txt, or a user's installed one): the env passes Gymnasium's own env checker, is a
gymnasium.Env with gymnasium.spaces, seeded through Env.reset's np_random, registered for
gymnasium.make with keyword arguments passed through, and VectorEnv is a gymnasium.vector.VectorEnv;
without gymnasium (a subprocess where the import fails) the same names stand on the package's own
spaces."""
import os
import subprocess
import sys
import unittest
import warnings

import numpy as np

import gymnasium
from gymnasium.utils.env_checker import check_env
import shm_traffic
from small import SMALL


class WithGymnasium(unittest.TestCase):
    def test_the_real_gymnasium_is_what_is_imported(self):
        self.assertTrue(shm_traffic.HAVE_GYMNASIUM)
        self.assertTrue(hasattr(gymnasium.utils, "env_checker"))

    def test_gymnasiums_env_checker_passes(self):
        # Made by gymnasium.make, so that the checker also remakes it in every render mode.
        env = gymnasium.make("shm_traffic/BridgeInspection-v0", render_mode="rgb_array", **SMALL).unwrapped
        with warnings.catch_warnings(record=True) as said:
            warnings.simplefilter("always")
            check_env(env)  # raises on a broken contract; steps with unmasked samples of the space
        self.assertEqual([str(w.message) for w in said], [])
        env.close()

    def test_an_action_outside_the_mask_holds_the_cell(self):
        env = shm_traffic.BridgeInspectionEnv(**SMALL)
        _, info = env.reset(seed=5)
        banned = int(np.flatnonzero(info["action_mask"] == 0)[0])
        before = env.metrics()["completion_time_s"]
        _, reward, term, trunc, info = env.step(banned)
        self.assertEqual(info["refused"], 1.0)
        self.assertEqual(reward, -1.0)  # r_m: a refused action never waits cheaper than a pause
        self.assertGreater(env.metrics()["completion_time_s"], before)
        env.close()

    def test_env_is_a_gymnasium_env_with_gymnasium_spaces(self):
        env = shm_traffic.BridgeInspectionEnv(**SMALL)
        self.assertIsInstance(env, gymnasium.Env)
        self.assertIsInstance(env.observation_space, gymnasium.spaces.Box)
        self.assertIsInstance(env.action_space, gymnasium.spaces.Discrete)
        self.assertEqual(env.observation_space.dtype, np.float32)
        self.assertEqual(int(env.action_space.n), 5)
        obs, info = env.reset(seed=3)
        self.assertEqual(env.np_random_seed, 3)  # seeded through gymnasium.Env.reset
        self.assertIn(obs, env.observation_space)
        mask = info["action_mask"]
        a = env.action_space.sample(mask=mask)
        self.assertEqual(mask[a], 1)
        obs2, r, term, trunc, info = env.step(a)
        self.assertIsInstance(r, float)
        self.assertTrue(obs2.dtype == np.float32 and obs2 in env.observation_space)
        first = env.reset(seed=3)[0]
        np.testing.assert_array_equal(first, obs)
        env.close()

    def test_make_passes_keyword_arguments_through(self):
        self.assertIn("shm_traffic/BridgeInspection-v0", gymnasium.registry)
        env = gymnasium.make("shm_traffic/BridgeInspection-v0", **dict(SMALL, env__max_steps=2))
        self.assertIsInstance(env.unwrapped, shm_traffic.BridgeInspectionEnv)
        self.assertEqual(env.unwrapped.deck["max_steps"], 2)
        _, info = env.reset(seed=0)
        for _ in range(2):
            _, _, term, trunc, info = env.step(int(np.flatnonzero(info["action_mask"])[0]))
        self.assertTrue(trunc)
        self.assertIn("episode", info)
        env.close()

    def test_vector_env_is_a_gymnasium_vector_env(self):
        venv = shm_traffic.VectorEnv(2, **SMALL)
        try:
            self.assertIsInstance(venv, gymnasium.vector.VectorEnv)
            self.assertIsInstance(venv.action_space, gymnasium.spaces.MultiDiscrete)
            np.testing.assert_array_equal(venv.action_space.nvec, [5, 5])
            self.assertEqual(venv.metadata["autoreset_mode"], gymnasium.vector.AutoresetMode.NEXT_STEP)
            obs, info = venv.reset(seed=1)
            self.assertEqual(obs.shape, (2,) + venv.single_observation_space.shape)
        finally:
            venv.close()


class WithoutGymnasium(unittest.TestCase):
    def test_the_own_spaces_stand_in(self):
        # gymnasium set to None in sys.modules makes `import gymnasium` fail, as when it is absent.
        code = ("import sys; sys.modules['gymnasium'] = None\n"
                "import numpy as np, shm_traffic\n"
                "from shm_traffic import spaces\n"
                "assert not shm_traffic.HAVE_GYMNASIUM\n"
                "assert shm_traffic.BridgeInspectionEnv.__mro__[1] is object\n"
                f"env = shm_traffic.BridgeInspectionEnv(**{SMALL!r})\n"
                "assert type(env.observation_space) is spaces.Box and type(env.action_space) is spaces.Discrete\n"
                "obs, info = env.reset(seed=3)\n"
                "assert obs in env.observation_space and info['action_mask'].dtype == np.int8\n"
                "np.testing.assert_array_equal(env.reset(seed=3)[0], obs)\n"
                "print('ok')\n")
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             cwd=os.path.dirname(os.path.abspath(__file__)))
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertEqual(out.stdout.strip(), "ok")


if __name__ == "__main__":
    unittest.main()
