"""What the analysis scripts (sideways_falls.py, joint_convention.py,
ball_footing.py) share on their command lines: the condition and the
scenario they start from with its `--set KEY=VALUE`s, refused in one line
with exit 2 (their parser is one_line_parser.OneLineParser)."""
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


def add_condition_arguments(parser, ball, legs, terrain="flat", controller="lcpg+roc"):
    """--ball, --legs, --terrain, --controller: one condition of the paper, with these defaults."""
    parser.add_argument("--ball", default=ball)
    parser.add_argument("--legs", default=legs)
    parser.add_argument("--terrain", default=terrain)
    parser.add_argument("--controller", default=controller)


def condition_scenario(args):
    """The scenario of the condition the arguments name (add_condition_arguments),
    on --robot's file, with --set's assignments."""
    s = robot_scenario(args.robot)
    s.world.ball = args.ball
    s.world.legs = args.legs
    s.world.terrain = args.terrain
    s.controller.variant = args.controller
    apply_settings(s, args.set)
    return s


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
