"""Spaces: gymnasium.spaces when gymnasium is importable, else two small ones with the same interface.

The fallbacks keep what code written against Gymnasium uses: ``shape``, ``dtype``, ``n``, ``low``,
``high``, ``seed()``, ``sample(mask=...)`` and ``contains()`` (also as ``x in space``).
"""
import numpy as np

try:
    import gymnasium
    from gymnasium.spaces import Box, Discrete
    HAVE_GYMNASIUM = True
except ImportError:  # Debian has no gymnasium package; the env keeps the same API without it
    gymnasium = None
    HAVE_GYMNASIUM = False

    class Box:
        """A box of float32 values in [low, high], like gymnasium.spaces.Box."""

        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            self.dtype = np.dtype(dtype)
            self.shape = tuple(shape) if shape is not None else np.shape(low)
            self.low = np.broadcast_to(np.asarray(low, self.dtype), self.shape).copy()
            self.high = np.broadcast_to(np.asarray(high, self.dtype), self.shape).copy()
            self.np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            self.np_random = np.random.default_rng(seed)
            return [seed]

        def sample(self, mask=None):
            if mask is not None:
                raise ValueError("Box.sample takes no mask")
            return self.np_random.uniform(self.low, self.high, self.shape).astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                    and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

        __contains__ = contains

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    class Discrete:
        """The actions 0 .. n-1, like gymnasium.spaces.Discrete (start 0)."""

        def __init__(self, n, seed=None):
            self.n = int(n)
            self.start = 0
            self.shape = ()
            self.dtype = np.dtype(np.int64)
            self.np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            self.np_random = np.random.default_rng(seed)
            return [seed]

        def sample(self, mask=None):
            """A uniform action; with ``mask`` (int8, one per action) uniform over the 1 entries."""
            if mask is None:
                return np.int64(self.np_random.integers(self.n))
            mask = np.asarray(mask)
            if mask.dtype != np.int8 or mask.shape != (self.n,):
                raise ValueError(f"mask must be int8 of shape ({self.n},), got {mask.dtype} {mask.shape}")
            allowed = np.flatnonzero(mask == 1)
            if allowed.size == 0:  # Gymnasium's rule: no allowed action gives the start action
                return np.int64(self.start)
            return np.int64(self.np_random.choice(allowed))

        def contains(self, x):
            if isinstance(x, (int, np.integer)):
                return 0 <= int(x) < self.n
            x = np.asarray(x)
            return x.shape == () and np.issubdtype(x.dtype, np.integer) and 0 <= int(x) < self.n

        __contains__ = contains

        def __repr__(self):
            return f"Discrete({self.n})"
