"""argparse for the analysis scripts: bad input as one line `NAME: message`
and exit 2 (the project's rule for bad input). Apart from scenario_args so
that a script reading only records needs no scarab module."""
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
