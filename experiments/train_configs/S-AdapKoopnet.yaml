# S-AdapKoopnet on the SUMO-generated naturalistic-like data (experiments/data/sumo_generator.yaml).
# Budget run on a shared 2-core CPU: 20000 training windows x 3 epochs, lr 1e-3 decayed x0.6/epoch
# (the paper's lr 1e-5 over 25 epochs is not affordable here); batch 128 (paper 256) for more optimiser steps;
# L_C uses windows f = 0, F and one random f per batch (lc_windows: 1).
name: S-AdapKoopnet
variant: S-AdapKoopnet
description: "S-AdapKoopnet trained on SUMO-generated heterogeneous-IDM car-following data (budget run)"
data:
  type: sumo
  path: ../../cache/sumo_events.parquet
  stride: 6
  max_train_windows: 20000
  max_eval_windows: 8000
  split_seed: 0
training: {epochs: 3, lr: 1.0e-3, lr_decay: 0.6, batch_size: 128, seed: 0, lc_windows: 1, threads: 1}
out_dir: ../../trained_models
