# MLP on the same data, split and caps as AdapKoopnet-K3 (issue 14: the baseline rows of the generated-data
# table measured on the data the default model is trained on): wide SUMO data, SUMO excitation data and the
# OpenACC training split, each split by group (7:1:2, seed 0) and capped at 20000 training windows.
# CPU budget run (threads: 1), trained from scratch.
name: MLP-wide
variant: MLP
description: "MLP trained on wide SUMO data, SUMO excitation data and the OpenACC training split (AdapKoopnet-K3's data and split; budget run)"
data:
  type: mix
  path:
    - sumo:../../cache/sumo_events_wide.parquet
    - sumo:../../cache/sumo_events_excite.parquet
    - field:../../../shared/realdata/openacc_zalazone_human,../../../shared/realdata/openacc_astazero_human
  stride: 2
  max_train_windows: 20000
  max_eval_windows: 4000
  split_seed: 0
training: {epochs: 25, lr: 1.0e-3, lr_decay: 0.88, batch_size: 128, seed: 0, lc_windows: 2, threads: 1, device: cpu}
out_dir: ../../trained_models
work_dir: ../../runs/train-MLP-wide
