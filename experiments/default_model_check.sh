#!/usr/bin/env bash
# Closed-loop check for the controller's default model: each candidate drives the CAVs of
# the small scenario and of the large one at 20 % penetration (and of the large one with
# the OpenACC platoon-3 leader trace as head), against no control. Writes one folder per
# run under $OUT (default results/default_model); their metrics.json files are kept in
# trained_models/eval/default_model/ (table: python experiments/default_model_table.py [DIR],
# DIR/s1 and DIR/s2 for the other seeds).
set -euo pipefail
cd "$(dirname "$0")/.."
export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
K="${KOOPSUMO:-.venv/bin/koopsumo}"
OUT="${OUT:-results/default_model}"
MODELS="${MODELS:-AdapKoopnet-K AdapKoopnet-K2 AdapKoopnet-KD AdapKoopnet-K2D}"
TRACE="head={type: trace, file: traces/openacc_platoon3_leader.csv}"
for m in none $MODELS; do
  if [ "$m" = none ]; then c=(--set controller.type=none)
  else c=(--set controller.type=adapkooppc --set "controller.params.model=$m"); fi
  "$K" run small "${c[@]}" --out "$OUT/small_$m" --overwrite --quiet
  "$K" run large "${c[@]}" --set vehicles.penetration=0.2 --out "$OUT/large20_$m" --overwrite --quiet
  "$K" run large "${c[@]}" --set vehicles.penetration=0.2 --set "$TRACE" --out "$OUT/realleader20_$m" --overwrite --quiet
  for s in ${EXTRA_SEEDS:-1 2}; do  # the trace case again with other seeds (CAV positions, drivers)
    "$K" run large "${c[@]}" --set vehicles.penetration=0.2 --set seed="$s" --set "$TRACE" \
      --out "$OUT/s$s/realleader20_$m" --overwrite --quiet
  done
done
