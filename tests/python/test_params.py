"""Parameters as attributes (apps/python/scarab/_params.py): every field of
the scenario, robot file and controller is an attribute whose docstring
gives its unit and range, set through the checks of --set; dicts both ways."""
import os

import pytest

import scarab

SOURCE = os.path.abspath(os.environ.get("SCARAB_SOURCE_DIR", "."))


def test_every_field_is_an_attribute_with_its_value():
    s = scarab.Scenario()
    seen = set()

    def walk(section, key):
        for name in dir(section):
            value = getattr(section, name)
            if isinstance(value, scarab.Section):
                walk(value, f"{key}.{name}")
            else:
                assert value == s[f"{key}.{name}"], f"{key}.{name}"
                seen.add(f"{key}.{name}")

    for top in ("world", "controller", "trial", "robot"):
        walk(getattr(s, top), top)
    seen |= {"task", "seed", "robot_file"}
    assert seen == {f["key"] for f in s.fields()}


def test_a_field_documents_its_unit_and_range():
    s = scarab.Scenario()
    roc = type(s.controller.roc)
    assert roc.k_cf_rad_per_deg.__doc__ == "controller.roc.k_cf_rad_per_deg: number (rad/deg); allowed: 0 to 0.5"
    assert "(kg); allowed: 0.01 to 100" in type(s.world.ball_params).mass_kg.__doc__
    assert "allowed: flat, uneven, wall" in type(s.world).terrain.__doc__
    assert "controller.roc.k_cf_rad_per_deg" in roc.__doc__  # help() lists the section's fields
    units = {f["key"]: f["unit"] for f in s.fields()}
    assert units["world.feet.tarsus_stiffness_nm_per_rad"] == "N m/rad"
    assert units["robot.bodies.base_link.inertia_kgm2"] == "kg m^2"
    assert units["controller.pfn.psn_input_weight"] == ""  # a weight has no unit


def test_setting_an_attribute_is_checked_as_set_is():
    s = scarab.Scenario()
    s.world.terrain = "uneven"
    s.controller.roc.k_cf_rad_per_deg = 0.15
    s.robot.legs.L1.phase_group = 0
    s.seed = 1234
    assert s["world.terrain"] == "uneven" and s["controller.roc.k_cf_rad_per_deg"] == 0.15 and s.seed == 1234
    with pytest.raises(scarab.ConfigError, match=r"controller\.roc\.k_cf_rad_per_deg.*allowed: \[0, 0\.5\]"):
        s.controller.roc.k_cf_rad_per_deg = 2.0
    assert s.controller.roc.k_cf_rad_per_deg == 0.15  # a refused value changes nothing
    with pytest.raises(scarab.ConfigError, match="world.terrain"):
        s.world.terrain = "moon"
    with pytest.raises(AttributeError, match="no field 'mass'.*mass_kg"):
        s.world.ball_params.mass = 3.0
    with pytest.raises(AttributeError, match="no field 'L9'"):
        s.robot.legs.L9
    with pytest.raises(TypeError):
        s.seed = 1.5
    with pytest.raises(scarab.ConfigError, match=r"seed: expected an integer in \[0, 2147483647\]"):
        s.seed = 2 ** 70
    assert type(s).seed.__doc__ == "seed: integer; allowed: 0 to 2147483647"


def test_a_task_robot_and_controller_file_load_into_attributes():
    walking = scarab.Scenario(task="walking")
    assert walking.task == "walking"
    quadruped = scarab.Scenario(robot=os.path.join(SOURCE, "configs", "robots", "alpha-quadruped.yaml"))
    assert quadruped.robot.name == "ALPHA-Q" and sorted(dir(quadruped.robot.legs)) == ["L1", "L3", "R1", "R3"]
    assert quadruped.robot.legs.R3.role == "hind"
    authors = scarab.Scenario(file=os.path.join(SOURCE, "configs", "controller", "authors_simulation.yaml"))
    assert authors.controller.roc.k_ft_rad_per_deg != scarab.Scenario().controller.roc.k_ft_rad_per_deg


def test_dicts_both_ways():
    s = scarab.Scenario(task="walking")
    s.world.ball_params.mass_kg = 3.5
    again = scarab.Scenario.from_dict(s.to_dict())
    assert again.to_yaml() == s.to_yaml()
    assert s.world.ball_params.to_dict()["mass_kg"] == 3.5
    part = scarab.Scenario.from_dict({"trial": {"time_limit_s": 7.0}})
    assert part.trial.time_limit_s == 7.0 and part.world.terrain == scarab.Scenario().world.terrain
    with pytest.raises(scarab.ConfigError, match="time_limit_s"):
        scarab.Scenario.from_dict({"trial": {"time_limit_s": -1}})
    with pytest.raises(scarab.ConfigError, match="no_such_key"):
        scarab.Scenario.from_dict({"trial": {"no_such_key": 1}})
