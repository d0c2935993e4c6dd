"""A stand-in for gymnasium (not packaged for Debian 12), with the part of
its API (1.0) that scarab's registration uses: Env, register, make (a
string entry point "module:attr", the environment wrapped as gymnasium 1.0
wraps it: no attribute passes through a wrapper, only .unwrapped),
registry, spaces.Box and spaces.Dict. Only tests/python/test_gym.py puts it
on the path; it decides nothing about scarab."""
import importlib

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


class Wrapper(Env):
    """gymnasium 1.0's Wrapper: forwards reset and step, spaces; no
    __getattr__ (1.0 removed it)."""

    def __init__(self, env):
        self.env = env
        self.observation_space, self.action_space = env.observation_space, env.action_space

    def reset(self, *, seed=None, options=None):
        return self.env.reset(seed=seed, options=options)

    def step(self, action):
        return self.env.step(action)

    @property
    def unwrapped(self):
        return self.env.unwrapped


Env.unwrapped = property(lambda self: self)


def make(id, **kwargs):
    spec = registry[id]
    entry = spec.entry_point
    if isinstance(entry, str):
        module, _, attr = entry.partition(":")
        entry = getattr(importlib.import_module(module), attr)
    return Wrapper(entry(**{**spec.kwargs, **kwargs}))
