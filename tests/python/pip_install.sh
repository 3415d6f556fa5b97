#!/bin/sh
# `pip install .` offline into a fresh virtual environment (CTest python_pip): the source tree
# (as a checkout has it: no build directories) copied to scratch, a venv with the system's
# site-packages (numpy, setuptools and wheel from Debian), pip install --no-build-isolation
# --no-index reusing BUILD_DIR (setup.py's HARDPOINT_BUILD_DIR), then the module imported from
# the venv, outside both trees, and a sweep run with it.
# Usage: pip_install.sh SOURCE_DIR BUILD_DIR PYTHON
set -eu
src=$1 build=$2 python=$3
work=$(mktemp -d "${TMPDIR:-/tmp}/hp_pip.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir "$work/src"
(cd "$src" && tar --exclude=./build --exclude='./build-*' --exclude=./runs --exclude=./out --exclude=./.git \
  --exclude='*.egg-info' -cf - .) | tar -C "$work/src" -xf -
"$python" -m venv --system-site-packages "$work/venv"
unset PYTHONPATH
HARDPOINT_BUILD_DIR=$build "$work/venv/bin/python" -m pip install --quiet --no-build-isolation --no-index "$work/src"
cd "$work"
"$work/venv/bin/python" - "$work/venv" "$src/examples/gt3/gt3.yaml" <<'PY'
import sys
import hardpoint
venv, model = sys.argv[1:]
assert hardpoint.__file__.startswith(venv + "/"), hardpoint.__file__
r = hardpoint.Model.load(model).simulate("heave", -10, 10, 5)
assert len(r) == 5 and r.complete
print("pip: hardpoint", hardpoint.__version__, "installed in", hardpoint.__file__)
PY
