"""argparse for the analysis scripts: bad input as one line `NAME: message`
and exit 2 (the project's rule for bad input), and their --seeds A-B. Apart
from scenario_args so that a script reading only records needs no scarab
module."""
import argparse
import sys


class OneLineParser(argparse.ArgumentParser):
    """argparse, with bad input as one line `NAME: message` and exit 2."""

    def __init__(self, name, **kwargs):
        super().__init__(**kwargs)
        self.script_name = name

    def error(self, message):
        print(f"{self.script_name}: {message}", file=sys.stderr)
        sys.exit(2)


def seed_range(text):
    """--seeds A-B (or one seed A) as a range; argparse.ArgumentTypeError unless A <= B are integers."""
    first, dash, last = text.partition("-")
    try:
        seeds = range(int(first), int(last if dash else first) + 1)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text}: expected A-B (seeds, A <= B)") from None
    if not seeds:
        raise argparse.ArgumentTypeError(f"{text}: expected A-B with A <= B")
    return seeds
