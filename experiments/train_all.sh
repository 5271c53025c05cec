#!/usr/bin/env bash
# Regenerate the SUMO training data and every shipped model (about 20 min on an idle 2-core CPU with threads: 1; data 2 min).
# Usage: bash experiments/train_all.sh [--skip-data]
set -euo pipefail
cd "$(dirname "$0")/.."
export PYTHONPATH="${PYTHONPATH:-}:$(pwd)"
PY="${PYTHON:-.venv/bin/python}"  # the project venv unless PYTHON says otherwise
if [[ "${1:-}" != "--skip-data" ]]; then
  "$PY" -m koopsumo.data.sumo_generator experiments/data/sumo_generator.yaml
fi
for name in AdapKoopnet AdapKoopnet-OpenACC S-AdapKoopnet Koopnet N-Koopnet MLP LSTM N-AdapKoopnet; do
  "$PY" -m koopsumo.train "experiments/train_configs/${name}.yaml" --resume
done
