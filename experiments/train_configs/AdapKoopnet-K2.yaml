# AdapKoopnet-K2: the physics-structured AdapKoopnet-K (see koopsumo/models/koopnet.py) trained on the
# WIDER SUMO data (experiments/data/sumo_generator_wide.yaml: 0-35 m/s incl. stop-and-go with full stops,
# wide driver ranges, IDM/EIDM/Krauss/W99/ACC) PLUS the OpenACC training split (human drivers), both split
# by group (a pair's pieces and pairs sharing a vehicle stay in one split; each source split on its own,
# seed 0, as the evaluator does). Each source capped at 12000 training windows. Fine-tuned from
# AdapKoopnet-K (its normalisation kept). Budget run on a shared 2-core CPU (threads: 1; measured under load ~17: 8 s per batch with two OpenMP threads, 2.8 s with one).
name: AdapKoopnet-K2
variant: AdapKoopnet-K
description: "Physics-structured AdapKoopnet (as AdapKoopnet-K) fine-tuned from AdapKoopnet-K on wide SUMO data (0-35 m/s, stop-and-go, IDM/EIDM/Krauss/W99/ACC drivers) plus the OpenACC training split (budget run)"
data:
  type: mix
  path:
    - sumo:../../cache/sumo_events_wide.parquet
    - field:../../../shared/realdata/openacc_zalazone_human,../../../shared/realdata/openacc_astazero_human
  stride: 2
  max_train_windows: 12000
  max_eval_windows: 4000
  split_seed: 0
training: {epochs: 3, lr: 5.0e-4, lr_decay: 0.8, batch_size: 128, seed: 0, lc_windows: 1, threads: 1, device: cpu, init_from: ../../trained_models/AdapKoopnet-K}
out_dir: ../../trained_models
