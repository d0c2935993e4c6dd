"""What the analysis scripts (sideways_falls.py, joint_convention.py) share
on their command lines: the scenario they start from with its `--set
KEY=VALUE`s, refused in one line with exit 2 (their parser is
one_line_parser.OneLineParser)."""
import sys

import scarab

# Keys a script sets itself (the seed per trial; a task or robot file would
# reset the condition): its --seeds or --first-seed and --robot take them.
PRESET_KEYS = ("seed", "task", "robot_file")


def add_scenario_arguments(parser):
    """--robot FILE and --set KEY=VALUE (repeatable), which robot_scenario and apply_settings take."""
    parser.add_argument("--robot", help="a robot file instead of ALPHA's (configs/robots/alpha.yaml)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="any scenario field, as `scarab run --set` takes it (repeatable)")


def robot_scenario(robot):
    """The default scenario, on the robot file `robot` (None: ALPHA's)."""
    return scarab.Scenario(robot=robot) if robot else scarab.Scenario()


def check_key(key):
    """A ConfigError for a key the script sets itself."""
    if key in PRESET_KEYS:
        raise scarab.ConfigError(f"{key} is this script's own (allowed: any other field)")


def apply_settings(scenario, assignments):
    """Each KEY=VALUE of --set on the scenario; a preset key or a malformed one is a ConfigError."""
    for assignment in assignments:
        key, equals, value = assignment.partition("=")
        if not equals:
            raise scarab.ConfigError(f"--set {assignment}: expected KEY=VALUE")
        try:
            check_key(key)
        except scarab.ConfigError as error:
            raise scarab.ConfigError(f"--set {assignment}: {error}") from None
        scenario.set(key, value)


def refuse(name, error):
    """Bad input found while running: one line `NAME: error` on stderr, and the exit code 2."""
    print(f"{name}: {error}", file=sys.stderr)
    return 2
