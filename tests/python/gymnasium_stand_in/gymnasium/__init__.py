"""A stand-in for gymnasium (not packaged for Debian 12), with the part of
its API (1.0) that scarab's registration uses: Env, register, make,
registry, spaces.Box and spaces.Dict. Only tests/python/test_gym.py puts it
on the path; it decides nothing about scarab."""
import numpy as np

from . import spaces  # noqa: F401

registry = {}


class Env:
    metadata = {"render_modes": []}

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self.np_random = np.random.default_rng(seed)

    def step(self, action):
        raise NotImplementedError


class EnvSpec:
    def __init__(self, id, entry_point, kwargs):
        self.id, self.entry_point, self.kwargs = id, entry_point, dict(kwargs or {})


def register(id, entry_point, kwargs=None, **_):
    if id in registry:
        raise ValueError(f"{id} is registered already")
    registry[id] = EnvSpec(id, entry_point, kwargs)


def make(id, **kwargs):
    spec = registry[id]
    return spec.entry_point(**{**spec.kwargs, **kwargs})
