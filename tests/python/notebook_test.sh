#!/usr/bin/env bash
# The worked notebook (docs/notebooks/own-controller.ipynb), executed headless as a user would
# run it; its figures must exist and be pictures. Usage: notebook_test.sh PYTHON SOURCE_DIR BINARY_DIR
set -euo pipefail
python=$1 source=$2 binary=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$source/docs/notebooks"
unset MPLBACKEND  # the kernel's inline backend puts the figures into the notebook
PYTHONPATH="$binary/python" STICKSLIP_FIGURES="$work" PYDEVD_DISABLE_FILE_VALIDATION=1 \
  "$python" -m jupyter nbconvert --to notebook --execute own-controller.ipynb --output "$work/executed.ipynb" \
  --ExecutePreprocessor.timeout=600 2> "$work/nbconvert.log" || { cat "$work/nbconvert.log" >&2; exit 1; }
"$python" - "$work" <<'PY'
import json, pathlib, sys
work = pathlib.Path(sys.argv[1])
for name in ("notebook-traces.png", "notebook-map.png", "notebook-frame.png"):
    data = (work / name).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20000, name
notebook = json.loads((work / "executed.ipynb").read_text())
errors = [o for c in notebook["cells"] for o in c.get("outputs", []) if o.get("output_type") == "error"]
assert not errors, errors
images = [o for c in notebook["cells"] for o in c.get("outputs", []) if "image/png" in o.get("data", {})]
assert len(images) >= 3, len(images)
print("notebook ran:", len(notebook["cells"]), "cells,", len(images), "figures")
PY
