#!/usr/bin/env bash
# Set up koopsumo in ./.venv (idempotent). Everything comes from PyPI: SUMO, libsumo,
# torch, OSQP. Choose the torch build with KOOPSUMO_TORCH (a pip requirement);
# the default takes the CPU wheel that these machines keep on disk.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
TORCH_REQ=${KOOPSUMO_TORCH:-torch==2.13.0}
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
. .venv/bin/activate
pip_q() { python -m pip install -q --disable-pip-version-check "$@"; }
# torch first: a plain 'torch' requirement would otherwise resolve to a multi-GB CUDA build
if ! python -c "import torch" >/dev/null 2>&1; then
  pip_q $TORCH_REQ
fi
pip_q -e ".[test,cluster,qp]"
python -c "import libsumo, osqp, torch, koopsumo" || { echo "setup failed: koopsumo does not import" >&2; exit 1; }
