"""The spaces the env uses without gymnasium: the interface Gymnasium's Box and Discrete have."""
import sys
import unittest

import numpy as np

sys.modules["gymnasium"] = None  # as on a machine without it: `import gymnasium` fails
from shm_traffic import spaces  # noqa: E402


class Spaces(unittest.TestCase):
    def test_discrete_sample_respects_the_mask(self):
        d = spaces.Discrete(5)
        d.seed(1)
        mask = np.array([0, 1, 0, 1, 0], dtype=np.int8)
        self.assertEqual({int(d.sample(mask=mask)) for _ in range(200)}, {1, 3})
        self.assertTrue(d.contains(4) and 4 in d and not d.contains(5) and not d.contains(-1))
        with self.assertRaises(ValueError):
            d.sample(mask=np.ones(5, dtype=bool))

    def test_box_bounds_dtype_and_seeded_samples(self):
        b = spaces.Box(0.0, 1.0, shape=(3,), dtype=np.float32)
        self.assertEqual((b.shape, b.dtype), ((3,), np.float32))
        b.seed(4)
        x = b.sample()
        b.seed(4)
        np.testing.assert_array_equal(x, b.sample())
        self.assertTrue(b.contains(x))
        self.assertFalse(b.contains(np.array([0.5, 1.5, 0.5], dtype=np.float32)))
        self.assertFalse(b.contains(np.zeros(4, dtype=np.float32)))


if __name__ == "__main__":
    unittest.main()
