#!/usr/bin/env bash
# Regenerate the SUMO training data and every shipped model (about 40 min on 2 CPU cores).
# Usage: bash experiments/train_all.sh [--skip-data]
set -euo pipefail
cd "$(dirname "$0")/.."
export PYTHONPATH="${PYTHONPATH:-}:$(pwd)"
if [[ "${1:-}" != "--skip-data" ]]; then
  python -m koopsumo.data.sumo_generator experiments/data/sumo_generator.yaml
fi
for name in AdapKoopnet AdapKoopnet-OpenACC S-AdapKoopnet Koopnet N-Koopnet MLP LSTM N-AdapKoopnet; do
  python -m koopsumo.train "experiments/train_configs/${name}.yaml" --resume
done
