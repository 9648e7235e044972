"""The spaces of skyroute's environments: gymnasium.spaces when gymnasium is importable,
else these plain descriptions with the same attributes (shape, dtype, low, high, n) and
the same contains() and sample()."""
import numpy as np

try:
    import gymnasium
except ImportError:  # the module works without it (docs/python.md)
    gymnasium = None


class Box:
    """A box of float32 values between low and high, element by element."""

    def __init__(self, low, high, shape=None, dtype=np.float32):
        self.low = np.asarray(low, dtype=dtype)
        self.high = np.asarray(high, dtype=dtype)
        self.shape = tuple(shape) if shape is not None else self.low.shape
        self.dtype = np.dtype(dtype)
        self._rng = np.random.default_rng()

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and x.dtype == self.dtype
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    def sample(self):
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        return self._rng.uniform(low, high, self.shape).astype(self.dtype)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class Discrete:
    """The integers 0 .. n-1."""

    def __init__(self, n):
        self.n = int(n)
        self.shape = ()
        self.dtype = np.dtype(np.int64)
        self._rng = np.random.default_rng()

    def contains(self, x):
        return np.issubdtype(np.asarray(x).dtype, np.integer) and 0 <= int(x) < self.n

    def sample(self):
        return np.int64(self._rng.integers(self.n))

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def __repr__(self):
        return f"Discrete({self.n})"


class MultiDiscrete:
    """A batch of Discrete(n): each element in 0 .. n-1."""

    def __init__(self, nvec):
        self.nvec = np.asarray(nvec, dtype=np.int64)
        self.shape = self.nvec.shape
        self.dtype = np.dtype(np.int64)
        self._rng = np.random.default_rng()

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.issubdtype(x.dtype, np.integer)
                and bool(np.all(x >= 0)) and bool(np.all(x < self.nvec)))

    def sample(self):
        return self._rng.integers(self.nvec).astype(np.int64)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)


def box(low, high):
    """The observation space of one environment."""
    if gymnasium is not None:
        return gymnasium.spaces.Box(low=low, high=high, dtype=np.float32)
    return Box(low, high)


def discrete(n):
    """The action space of one environment."""
    if gymnasium is not None:
        return gymnasium.spaces.Discrete(n)
    return Discrete(n)


def batched_box(low, high, num_envs):
    """The observation space of num_envs environments."""
    return box(np.tile(low, (num_envs, 1)), np.tile(high, (num_envs, 1)))


def batched_discrete(n, num_envs):
    """The action space of num_envs environments."""
    if gymnasium is not None:
        return gymnasium.spaces.MultiDiscrete(np.full(num_envs, n))
    return MultiDiscrete(np.full(num_envs, n))
