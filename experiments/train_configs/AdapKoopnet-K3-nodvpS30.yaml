# AdapKoopnet-K3-nodvpS30 (issue #28 item 2): AdapKoopnet-K3-nodvpS (prediction loss alone, no dv term, A's
# eigenvalues kept within 0.998 by a penalty) with the prediction loss over 30 steps (3.6 s) instead of 15 (1.8 s),
# so that the 1.8 s column lies inside the loss and the rollout is fitted to twice the controller's horizon of 1.2 s.
# Windows are P + F = 61 steps (the same split by group and caps); the best epoch is chosen on the 30-step loss.
name: AdapKoopnet-K3-nodvpS30
variant: AdapKoopnet-KD
description: "AdapKoopnet-K3-nodvpS trained on a 30-step (3.6 s) prediction loss instead of 15 steps (1.8 s)"
model: {F: 30}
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
training: {epochs: 25, lr: 1.0e-3, lr_decay: 0.88, batch_size: 128, seed: 0, lc_windows: 1, threads: 1, device: cpu, loss_es_weights: [1, 45.4, 0], drop_losses: [L_E], spectral_penalty: 100, spectral_max: 0.998}
out_dir: ../../trained_models
work_dir: ../../runs/train-AdapKoopnet-K3-nodvpS30
