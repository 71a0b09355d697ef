#!/usr/bin/env bash
# `pip install .` into a fresh virtual environment, offline (--no-index: nothing may be
# downloaded), reusing the build under test; then the installed module runs and draws from
# another folder. Usage: pip_install_test.sh PYTHON SOURCE_DIR BINARY_DIR
set -euo pipefail
python=$1 source=$2 binary=$3
unset PYTHONPATH  # the installed module, not the build's
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$python" -m venv --system-site-packages "$work/venv"
STICKSLIP_BUILD_DIR="$binary" "$work/venv/bin/pip" install --no-index --quiet "$source"
cd "$work"
"$work/venv/bin/python" - "$source" <<'PY'
import pathlib, sys
import stickslip
here = pathlib.Path(stickslip.__file__).parent
assert "venv" in str(here), here
assert (here / "stickslip-render.so").is_file() and not (here / "stickslip-render.so").is_symlink()
runs = stickslip.simulate(pathlib.Path(sys.argv[1]) / "scenarios" / "nominal.json", ["pid"])
assert runs["pid"].metrics["suppressed"]
assert stickslip.frame(pathlib.Path(sys.argv[1]) / "scenarios" / "nominal.json", 5, size=(320, 180)).shape == (180, 320, 3)
print("installed and ran from", here)
PY
