#!/usr/bin/env bash
# Build the wheel, install it into a fresh virtual environment outside the source tree,
# and run the README's main job and a sweep smoke test from an empty folder there.
# This is what a user gets from `pip install koopsumo-*.whl`: no checkout, no repo paths.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
PY=${PYTHON:-python3}
TORCH_REQ=${KOOPSUMO_TORCH:-torch==2.13.0}
WORK=$(mktemp -d /tmp/koopsumo-wheel-XXXXXX)
trap 'rm -rf "$WORK"' EXIT
"$ROOT/.venv/bin/python" -m pip wheel -q --no-deps --disable-pip-version-check -w "$WORK/dist" "$ROOT"
WHEEL=$(ls "$WORK"/dist/koopsumo-*.whl)
echo "wheel: $(basename "$WHEEL") ($("$ROOT/.venv/bin/python" -c "import sys, zipfile; print(len(zipfile.ZipFile(sys.argv[1]).namelist()))" "$WHEEL") files)"
"$PY" -m venv "$WORK/venv"
pip_q() { "$WORK/venv/bin/python" -m pip install -q --disable-pip-version-check "$@"; }
pip_q $TORCH_REQ
pip_q "$WHEEL"
mkdir "$WORK/elsewhere"
cd "$WORK/elsewhere"
K="$WORK/venv/bin/koopsumo"
"$K" --version
# the main job, by the names the README uses, from a folder with no koopsumo files in it
"$K" run small --set controller.type=adapkooppc --set duration=12 --out run_small --quiet
test -f run_small/metrics.json
"$WORK/venv/bin/python" -m koopsumo.run small --set controller.type=adapkooppc --set controller.params.model=AdapKoopnet-K \
  --set duration=6 --out run_small_by_name --quiet
# sweep smoke test: two short runs
cat > sweep.yaml <<'YAML'
name: wheel_smoke
base: small
set: {duration: 6}
grid:
  controller.type: [none, adapkooppc]
YAML
"$K" sweep sweep.yaml --workers 1 --out sweep_out
test -f sweep_out/results.csv
echo "wheel check: ok"
