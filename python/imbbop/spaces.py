"""Observation and action spaces without the gymnasium package.

When gymnasium is importable its own spaces are used (imbbop.envs passes these constructors'
arguments to gymnasium.spaces); otherwise these small classes with the same names, attributes
and methods stand in: Box (low, high, shape, dtype), Discrete (n), Tuple (spaces), each with
sample(), contains(x), seed(seed) and equality.
"""
import numpy as np

try:  # pragma: no cover - depends on the machine
    import gymnasium.spaces as _gym_spaces
except ImportError:  # pragma: no cover
    _gym_spaces = None

HAVE_GYMNASIUM = _gym_spaces is not None


class _Space:
    def __init__(self, seed=None):
        self._np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        """Reseeds sample()."""
        self._np_random = np.random.default_rng(seed)
        return [seed]

    @property
    def np_random(self):
        return self._np_random

    def __contains__(self, x):
        return self.contains(x)


class Box(_Space):
    """A box of reals: low <= x <= high elementwise (finite bounds), shape, dtype."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        super().__init__(seed)
        self.dtype = np.dtype(dtype)
        low = np.asarray(low, dtype=self.dtype)
        high = np.asarray(high, dtype=self.dtype)
        if shape is None:
            shape = low.shape
        self.shape = tuple(shape)
        self.low = np.broadcast_to(low, self.shape).copy()
        self.high = np.broadcast_to(high, self.shape).copy()

    def sample(self):
        return self.np_random.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype, "same_kind")
                and bool(np.all(np.isfinite(x))) and bool(np.all(x >= self.low))
                and bool(np.all(x <= self.high)))

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class Discrete(_Space):
    """The integers 0 .. n-1."""

    def __init__(self, n, seed=None):
        super().__init__(seed)
        self.n = int(n)
        self.shape = ()
        self.dtype = np.dtype(np.int64)

    def sample(self):
        return int(self.np_random.integers(self.n))

    def contains(self, x):
        if isinstance(x, (bool, np.bool_)):
            return False
        if isinstance(x, (int, np.integer)):
            return 0 <= int(x) < self.n
        if isinstance(x, np.ndarray) and x.shape == () and np.issubdtype(x.dtype, np.integer):
            return 0 <= int(x) < self.n
        return False

    def __eq__(self, other):
        return isinstance(other, Discrete) and self.n == other.n

    def __repr__(self):
        return f"Discrete({self.n})"


class Tuple(_Space):
    """A tuple of spaces: (x0, x1, ...) with xi in spaces[i]."""

    def __init__(self, spaces, seed=None):
        super().__init__(seed)
        self.spaces = tuple(spaces)
        self.shape = None
        self.dtype = None

    def seed(self, seed=None):
        seeds = np.random.SeedSequence(seed).spawn(len(self.spaces))
        for s, ss in zip(self.spaces, seeds):
            s.seed(int(ss.generate_state(1)[0]))
        return [seed]

    def sample(self):
        return tuple(s.sample() for s in self.spaces)

    def contains(self, x):
        return (isinstance(x, (tuple, list)) and len(x) == len(self.spaces)
                and all(s.contains(e) for s, e in zip(self.spaces, x)))

    def __getitem__(self, i):
        return self.spaces[i]

    def __len__(self):
        return len(self.spaces)

    def __eq__(self, other):
        return isinstance(other, Tuple) and self.spaces == other.spaces

    def __repr__(self):
        return "Tuple(" + ", ".join(map(repr, self.spaces)) + ")"


def box(low, high, dtype=np.float64):
    """A Box (gymnasium's when importable) from per-element bounds."""
    low = np.asarray(low, dtype=dtype)
    high = np.asarray(high, dtype=dtype)
    if HAVE_GYMNASIUM:
        return _gym_spaces.Box(low=low, high=high, dtype=dtype)
    return Box(low, high, dtype=dtype)


def discrete(n):
    """A Discrete (gymnasium's when importable)."""
    return _gym_spaces.Discrete(n) if HAVE_GYMNASIUM else Discrete(n)


def tuple_space(spaces):
    """A Tuple (gymnasium's when importable)."""
    return _gym_spaces.Tuple(spaces) if HAVE_GYMNASIUM else Tuple(spaces)
