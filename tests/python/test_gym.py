"""gymnasium's registration. gymnasium is not packaged for Debian 12, so
these tests put a stand-in with its API (tests/python/gymnasium_stand_in)
on the path of a fresh interpreter; without either, scarab registers
nothing and scarab.Env works alone."""
import os
import subprocess
import sys

STAND_IN = os.path.join(os.path.dirname(os.path.abspath(__file__)), "gymnasium_stand_in")

WITH_GYMNASIUM = """
import pickle
import sys
import numpy as np
import gymnasium
import scarab
assert scarab.gymnasium_ids == ["scarab/Rolling-v0", "scarab/Walking-v0"], scarab.gymnasium_ids
mine = scarab.Scenario()
env = gymnasium.make("scarab/Rolling-v0", scenario=mine, action="offsets", set={"trial.time_limit_s": 1.0})
assert mine.trial.time_limit_s != 1.0  # the caller's scenario is copied, not changed
assert isinstance(env, gymnasium.Env)
obs, info = env.reset(seed=1001)
assert env.observation_space.contains(obs), obs
assert env.action_space.shape == (18,)
steps = 0
while True:
    obs, reward, terminated, truncated, info = env.step(np.zeros(18))
    steps += 1
    assert env.observation_space.contains(obs), obs
    if terminated or truncated:
        break
scenario = env.unwrapped.scenario
plain = scarab.run(scenario, seed=1001).record
assert env.unwrapped.outcome().record["ball_distance_m"] == plain["ball_distance_m"]
goals = gymnasium.make("scarab/Rolling-v0", action="goals")
low, high = goals.action_space.low, goals.action_space.high
s = scarab.Scenario()
assert low[0] == s.robot.joints.L1.BC.min_rad and high[2] == s.robot.joints.L1.FT.max_rad
walking = gymnasium.make("scarab/Walking-v0", set={"trial.time_limit_s": 0.5})
assert walking.unwrapped.scenario.task == "walking"
obs, info = walking.reset(seed=1001)
assert "object_position" not in obs and walking.observation_space.contains(obs), obs
obs, *_ = walking.step(np.zeros(18))
assert walking.observation_space.contains(obs), obs
quadruped = gymnasium.make("scarab/Rolling-v0", robot=sys.argv[1])
assert quadruped.action_space.shape == (12,) and quadruped.observation_space["contacts"].shape == (4,)
# Every contact code is in the space, the wall's (3) too.
contacts = env.observation_space["contacts"]
assert contacts.contains(np.full(contacts.shape, len(scarab.foot_contacts) - 1, dtype=np.int32))
assert int(contacts.high.max()) == scarab.foot_contacts.index("wall") == 3
entry = gymnasium.registry["scarab/Rolling-v0"].entry_point
assert entry == "scarab._gym:ScarabEnv" and pickle.loads(pickle.dumps(scarab._gym.ScarabEnv)) is scarab._gym.ScarabEnv
print("registered", steps)
"""


def run_python(code, with_stand_in, *args):
    env = dict(os.environ)
    if with_stand_in:
        env["PYTHONPATH"] = STAND_IN + os.pathsep + env.get("PYTHONPATH", "")
    return subprocess.run([sys.executable, "-c", code, *args], env=env, capture_output=True, text=True)


def test_scarab_registers_its_environments_where_gymnasium_imports():
    source = os.path.abspath(os.environ.get("SCARAB_SOURCE_DIR", "."))
    r = run_python(WITH_GYMNASIUM, True, os.path.join(source, "configs", "robots", "alpha-quadruped.yaml"))
    assert r.returncode == 0, r.stderr
    assert "registered" in r.stdout


def test_without_gymnasium_nothing_is_registered_and_env_works():
    r = run_python("import scarab, importlib.util\n"
                   "assert importlib.util.find_spec('gymnasium') is None\n"
                   "assert scarab.gymnasium_ids == []\n"
                   "env = scarab.Env(scarab.Scenario())\n"
                   "env.reset(seed=1)\nenv.step()\nprint('ok')", False)
    assert r.returncode == 0, r.stderr
