#!/usr/bin/env bash
# Paper Table 2 on the generated SUMO test split and on the OpenACC test split.
# Writes trained_models/eval/{sumo_test,openacc_test}/ (table2.csv, per_step.csv, eval.json, figures).
set -euo pipefail
cd "$(dirname "$0")/.."
export PYTHONPATH="${PYTHONPATH:-}:$(pwd)"
PY="${PYTHON:-.venv/bin/python}"
"$PY" -m koopsumo.evaluate --data sumo:cache/sumo_events.parquet --split test --stride 6 \
  --max-windows 8000 --out trained_models/eval/sumo_test
OPENACC=../shared/realdata
"$PY" -m koopsumo.evaluate \
  --data "field:${OPENACC}/openacc_zalazone_human,${OPENACC}/openacc_astazero_human" \
  --split test --stride 2 --max-windows 8000 --out trained_models/eval/openacc_test
# issue 14: AdapKoopnet-K2 against AdapKoopnet-K, LSTM, MLP and the calibrated IDM
E=trained_models/eval/issue14
"$PY" -m koopsumo.evaluate --data "field:${OPENACC}/openacc_zalazone_human,${OPENACC}/openacc_astazero_human" \
  --models trained_models/AdapKoopnet-K2 trained_models/AdapKoopnet-K trained_models/LSTM trained_models/MLP \
  --no-plots --out $E/openacc_test
"$PY" -m koopsumo.evaluate --data sumo:cache/sumo_events_wide.parquet --stride 6 --max-windows 8000 \
  --models trained_models/AdapKoopnet-K2 trained_models/AdapKoopnet-K trained_models/LSTM trained_models/MLP \
  --no-plots --out $E/sumo_wide_test
