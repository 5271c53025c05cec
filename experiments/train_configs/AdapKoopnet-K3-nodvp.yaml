# AdapKoopnet-K3-nodvpp (issue #28 item 2): AdapKoopnet-K3-nodvp with the prediction loss alone
# (drop_losses [L_E]), i.e. the MLP/LSTM baselines' loss with dv's weight moved onto v: L_E (the predicted state at
# T+F against the encoding of the window ending there) also constrains the learned features, which the baselines
# have no counterpart of, and costs a second encoder pass per window.
name: AdapKoopnet-K3-nodvp
variant: AdapKoopnet-KD
description: "AdapKoopnet-K3 retrained with the prediction loss alone, without the dv term (its weight moved onto v)"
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
training: {epochs: 25, lr: 1.0e-3, lr_decay: 0.88, batch_size: 128, seed: 0, lc_windows: 1, threads: 1, device: cpu, loss_es_weights: [1, 45.4, 0], drop_losses: [L_E]}
out_dir: ../../trained_models
work_dir: ../../runs/train-AdapKoopnet-K3-nodvp
