"""gymnasium's registration, where gymnasium is importable (it is not
packaged for Debian 12; scarab.Env works without it).

    import gymnasium, scarab
    env = gymnasium.make("scarab/Rolling-v0", action="offsets")   # or robot=FILE, set={"world.terrain": "uneven"}
    obs, info = env.reset(seed=1001)

The environment is scarab.Env (the trial one control step at a time); this
wrapper adds only gymnasium's base class and its spaces, from the robot
file's joint limits.
"""
import math


def _spaces(scenario, action, spaces):
    """Observation and action spaces of scarab.Env for this scenario."""
    import numpy as np  # here, not at import: `import scarab` without gymnasium needs no numpy yet

    legs = scenario.legs
    lower, upper = [], []
    for leg in legs:
        for joint in ("BC", "CF", "FT"):
            lower.append(scenario[f"robot.joints.{leg}.{joint}.min_rad"])
            upper.append(scenario[f"robot.joints.{leg}.{joint}.max_rad"])
    lower, upper = np.array(lower), np.array(upper)
    joints = len(lower)
    if action == "goals":
        action_space = spaces.Box(lower, upper, shape=(joints,), dtype=np.float64)
    elif action == "offsets":  # an offset can move a joint across its whole range, no further
        action_space = spaces.Box(lower - upper, upper - lower, shape=(joints,), dtype=np.float64)
    else:
        action_space = spaces.Box(0.0, 0.0, shape=(joints,), dtype=np.float64)
    angle = spaces.Box(-180.0, 180.0, shape=(3,), dtype=np.float64)
    observation_space = spaces.Dict({
        "orientation_deg": angle,
        "imu_deg": spaces.Box(-180.0, 180.0, shape=(2,), dtype=np.float64),
        "joint_angles": spaces.Box(-math.pi, math.pi, shape=(joints,), dtype=np.float64),
        "contacts": spaces.Box(0, 2, shape=(len(legs),), dtype=np.int32),
        "object_position": spaces.Box(-np.inf, np.inf, shape=(3,), dtype=np.float64),
        "body_position": spaces.Box(-np.inf, np.inf, shape=(3,), dtype=np.float64),
    })
    return observation_space, action_space


def register():
    """Registers scarab/Rolling-v0 and scarab/Walking-v0 (one per task)
    with gymnasium; returns their ids, [] without gymnasium."""
    try:
        import gymnasium
        from gymnasium import spaces
    except ImportError:
        return []
    from ._scarab import Env, Scenario, tasks

    class ScarabEnv(gymnasium.Env):
        """scarab.Env as a gymnasium.Env: task and robot (a robot file)
        choose the scenario, or scenario gives it whole; set: {key: value}
        over it (the checks of --set); action: offsets, goals or none."""

        metadata = {"render_modes": []}

        def __init__(self, task="rolling", robot="", scenario=None, action="offsets", set=None):
            self.scenario = scenario if scenario is not None else Scenario(task=task, robot=robot)
            for key, value in (set or {}).items():
                self.scenario[key] = value
            self._env = Env(self.scenario, action)
            self.observation_space, self.action_space = _spaces(self.scenario, action, spaces)

        def reset(self, *, seed=None, options=None):
            super().reset(seed=seed)
            return self._env.reset(seed=seed)

        def step(self, action):
            return self._env.step(action)

        def outcome(self):
            return self._env.outcome()

    ids = []
    for task in tasks:
        env_id = f"scarab/{task.capitalize()}-v0"
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=ScarabEnv, kwargs={"task": task})
        ids.append(env_id)
    return ids
