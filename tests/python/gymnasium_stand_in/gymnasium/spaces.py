"""gymnasium.spaces' Box and Dict, as far as the stand-in needs them."""
import numpy as np


class Box:
    def __init__(self, low, high, shape=None, dtype=np.float32):
        self.dtype = np.dtype(dtype)
        self.shape = tuple(shape) if shape is not None else np.shape(low)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape)
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                and bool(np.all(x >= self.low) and np.all(x <= self.high)))

    def sample(self, rng=np.random.default_rng(0)):
        return rng.uniform(self.low, self.high).astype(self.dtype)


class Dict:
    def __init__(self, spaces):
        self.spaces = dict(spaces)

    def contains(self, x):
        return set(x) == set(self.spaces) and all(self.spaces[k].contains(v) for k, v in x.items())

    def __getitem__(self, key):
        return self.spaces[key]
