"""gymnasium's registration, where gymnasium is importable (it is not
packaged for Debian 12; scarab.Env works without it).

    import gymnasium, scarab
    env = gymnasium.make("scarab/Rolling-v0", action="offsets")   # or robot=FILE, set={"world.terrain": "uneven"}
    obs, info = env.reset(seed=1001)
    env.unwrapped.scenario, env.unwrapped.outcome()               # through gymnasium's wrappers

The environment is scarab.Env (the trial one control step at a time); this
wrapper adds only gymnasium's base class and its spaces, from the robot
file's joint limits. It is a module-level class (the entry point
"scarab._gym:ScarabEnv"), so that vector environments can pickle it.
"""
import math

from ._scarab import Env, Scenario, foot_contacts, tasks

try:
    import gymnasium
    from gymnasium import spaces
except ImportError:
    gymnasium = None


def observation_and_action_spaces(scenario, action):
    """gymnasium's spaces of scarab.Env for this scenario: the observation's
    keys (the object's only where there is one) and the action's bounds (a
    goal within the joint's limits; an offset within its range's width)."""
    import numpy as np  # here, not at import: `import scarab` without gymnasium needs no numpy yet

    lower, upper = [], []
    for leg in scenario.legs:
        for joint in ("BC", "CF", "FT"):
            lower.append(scenario[f"robot.joints.{leg}.{joint}.min_rad"])
            upper.append(scenario[f"robot.joints.{leg}.{joint}.max_rad"])
    lower, upper = np.array(lower), np.array(upper)
    joints = len(lower)
    if action == "goals":
        action_space = spaces.Box(lower, upper, shape=(joints,), dtype=np.float64)
    elif action == "offsets":
        action_space = spaces.Box(lower - upper, upper - lower, shape=(joints,), dtype=np.float64)
    else:
        action_space = spaces.Box(0.0, 0.0, shape=(joints,), dtype=np.float64)
    anywhere = spaces.Box(-np.inf, np.inf, shape=(3,), dtype=np.float64)
    observation = {
        "orientation_deg": spaces.Box(-180.0, 180.0, shape=(3,), dtype=np.float64),
        "imu_deg": spaces.Box(-180.0, 180.0, shape=(2,), dtype=np.float64),
        "joint_angles": spaces.Box(-math.pi, math.pi, shape=(joints,), dtype=np.float64),
        "contacts": spaces.Box(0, len(foot_contacts) - 1, shape=(len(scenario.legs),), dtype=np.int32),  # codes
        "body_position": anywhere,
    }
    if scenario.has_object:
        observation.update(object_position=anywhere, object_velocity=anywhere, object_angular_velocity=anywhere)
    return spaces.Dict(observation), action_space


if gymnasium is not None:

    class ScarabEnv(gymnasium.Env):
        """scarab.Env as a gymnasium.Env: task and robot (a robot file)
        choose the scenario, or scenario gives it whole (copied); set:
        {key: value} over it (the checks of --set); action: offsets, goals
        or none."""

        metadata = {"render_modes": []}

        def __init__(self, task="rolling", robot="", scenario=None, action="offsets", set=None):
            self.scenario = scenario.copy() if scenario is not None else Scenario(task=task, robot=robot)
            for key, value in (set or {}).items():
                self.scenario[key] = value
            self._env = Env(self.scenario, action)
            self.observation_space, self.action_space = observation_and_action_spaces(self.scenario, action)

        def reset(self, *, seed=None, options=None):
            super().reset(seed=seed)
            return self._env.reset(seed=seed)

        def step(self, action):
            return self._env.step(action)

        def outcome(self):
            """The trial so far, as scarab.run gives it."""
            return self._env.outcome()


def register():
    """Registers scarab/Rolling-v0 and scarab/Walking-v0 (one per task)
    with gymnasium; returns their ids, [] without gymnasium."""
    if gymnasium is None:
        return []
    ids = []
    for task in tasks:
        env_id = f"scarab/{task.capitalize()}-v0"
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point="scarab._gym:ScarabEnv", kwargs={"task": task})
        ids.append(env_id)
    return ids
