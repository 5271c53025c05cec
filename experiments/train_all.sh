#!/usr/bin/env bash
# Regenerate the SUMO training data and every shipped model (about 20 min on an idle 2-core CPU with threads: 1; data 2 min;
# the issue-14 wide data about 4 min and AdapKoopnet-K2 about 25 min more under load).
# Usage: bash experiments/train_all.sh [--skip-data]
set -euo pipefail
cd "$(dirname "$0")/.."
export PYTHONPATH="${PYTHONPATH:-}:$(pwd)"
PY="${PYTHON:-.venv/bin/python}"  # the project venv unless PYTHON says otherwise
if [[ "${1:-}" != "--skip-data" ]]; then
  "$PY" -m koopsumo.generate experiments/data/sumo_generator.yaml
fi
for name in AdapKoopnet AdapKoopnet-OpenACC S-AdapKoopnet Koopnet N-Koopnet MLP LSTM N-AdapKoopnet; do
  "$PY" -m koopsumo.train "experiments/train_configs/${name}.yaml" --resume
done
# issue 14: the wider SUMO data (0-35 m/s, stop-and-go, five SUMO car-following models) and AdapKoopnet-K2
# (fine-tuned from AdapKoopnet-K on it plus the OpenACC training split; ../shared/realdata beside the checkout)
if [[ "${1:-}" != "--skip-data" ]]; then
  "$PY" -m koopsumo.generate experiments/data/sumo_generator_wide.yaml
fi
"$PY" -m koopsumo.train experiments/train_configs/AdapKoopnet-K2.yaml --resume
# issue 14, the leader-step response: excitation data (leaders the history does not foretell) and AdapKoopnet-K3
# (window-MLP physics-structured model from scratch on wide + excitation SUMO data + the OpenACC training split,
# about 15 min), with the MLP / LSTM baselines on the same data and split (about 10 and 15 min)
if [[ "${1:-}" != "--skip-data" ]]; then
  "$PY" -m koopsumo.generate experiments/data/sumo_generator_excite.yaml
fi
for name in AdapKoopnet-K3 MLP-wide LSTM-wide; do
  "$PY" -m koopsumo.train "experiments/train_configs/${name}.yaml" --resume
done
