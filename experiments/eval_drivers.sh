#!/usr/bin/env bash
# Issue 14 (models of real drivers), the measurements behind docs/RESULTS.md "Models of real drivers":
# leader-step responses, the OpenACC test split against the IDM calibrated on its training split, the
# generated test splits against LSTM / MLP, and the rehearsal of a never-seen CSV.
# Writes trained_models/eval/issue14_k3/ (the committed outputs were made in parts: the *_lstm_wide and *_k3w
# folders hold the LSTM-wide and leader_step/wide_encoder rows on the same windows). Needs cache/sumo_events{,_wide,_excite}.parquet
# (python -m koopsumo.generate experiments/data/sumo_generator{,_wide,_excite}.yaml) and ../shared/realdata.
set -euo pipefail
cd "$(dirname "$0")/.."
export PYTHONPATH="${PYTHONPATH:-}:$(pwd)" OMP_NUM_THREADS=1
PY="${PYTHON:-.venv/bin/python}"
E=trained_models/eval/issue14_k3
mkdir -p $E
for m in AdapKoopnet-K AdapKoopnet-KD AdapKoopnet-K2D AdapKoopnet-K3; do
  for g in sumo_generator sumo_generator_wide; do
    "$PY" experiments/diagnose_adapkooppc.py --model trained_models/$m --step-only --drivers experiments/data/$g.yaml
  done
done > $E/step_response.txt
OPENACC=../shared/realdata
M="trained_models/AdapKoopnet-K3 trained_models/AdapKoopnet-K2D trained_models/AdapKoopnet-KD trained_models/AdapKoopnet-K"
B="trained_models/MLP-wide trained_models/LSTM-wide trained_models/MLP trained_models/LSTM"
"$PY" -m koopsumo.evaluate --data "field:${OPENACC}/openacc_zalazone_human,${OPENACC}/openacc_astazero_human" \
  --models $M $B --no-plots --out $E/openacc_test
for d in sumo_events_wide sumo_events_excite sumo_events; do
  "$PY" -m koopsumo.evaluate --data sumo:cache/$d.parquet --max-windows 8000 --models $M $B --no-plots --out $E/$d
done
"$PY" experiments/make_rehearsal_csv.py runs/rehearsal/urban_rehearsal.csv
"$PY" -m koopsumo.evaluate --data field:runs/rehearsal/urban_rehearsal.csv --models $M $B --no-plots \
  --out $E/rehearsal_csv
# AdapKoopnet-K3's recipe without real data (experiments/train_configs/leader_step/sumo_only.yaml), on OpenACC
if [[ -d runs/leader_step/sumo_only ]]; then
  "$PY" -m koopsumo.evaluate --data "field:${OPENACC}/openacc_zalazone_human,${OPENACC}/openacc_astazero_human" \
    --models runs/leader_step/sumo_only trained_models/AdapKoopnet-KD --no-plots --out $E/openacc_test_sumo_only
fi
# real data never seen: K3's recipe without ZalaZONE (leader_step/no_zalazone.yaml) on the ZalaZONE test split
if [[ -d runs/leader_step/no_zalazone ]]; then
  "$PY" -m koopsumo.evaluate --data "field:${OPENACC}/openacc_zalazone_human" --models runs/leader_step/no_zalazone \
    $( [[ -d runs/leader_step/sumo_only ]] && echo runs/leader_step/sumo_only ) trained_models/AdapKoopnet-KD \
    trained_models/AdapKoopnet-K trained_models/MLP trained_models/LSTM --no-plots --out $E/zalazone_never_seen
fi
