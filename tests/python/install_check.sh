#!/bin/sh
# The package as `make install-python` installs it (cmake --install
# --component python, here under a staging DESTDIR), imported by
# /usr/bin/python3 from outside the source and build trees: a trial runs.
# Arguments: CMAKE_COMMAND BUILD_DIR STAGE_DIR SITE_DIR
set -eu
cmake_command=$1 build=$2 stage=$3 site=$4
rm -rf "$stage"
DESTDIR="$stage" "$cmake_command" --install "$build" --component python >/dev/null
cd "$stage"
PYTHONPATH="$stage$site" /usr/bin/python3 - "$stage$site" <<'PYTHON'
import os, sys
import scarab
assert os.path.dirname(scarab.__file__) == os.path.join(sys.argv[1], "scarab"), scarab.__file__
s = scarab.Scenario()
s.trial.time_limit_s = 0.5
t = scarab.run(s, seed=1001)
assert t.table.shape[0] > 0 and t.record["seed"] == 1001
print("installed package:", os.path.dirname(scarab.__file__), "ran", t.table.shape[0], "control steps")
PYTHON
