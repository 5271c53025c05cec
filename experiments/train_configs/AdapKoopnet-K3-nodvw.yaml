# AdapKoopnet-K3-nodvww (issue #28 item 2): AdapKoopnet-K3-nodvw with the window-MLP encoder twice as wide
# (d_model 256; d = 128 stays, so A, B and the MPC are unchanged): 185k parameters, as many as MLP-wide (188k),
# where K3 has 86k. Same data, split, caps, epochs and schedule as K3 and MLP-wide.
name: AdapKoopnet-K3-nodvw
variant: AdapKoopnet-KD
model: {d_model: 256}
description: "AdapKoopnet-K3 retrained without the dv term (its weight moved onto v), with an encoder of d_model 256 (as many parameters as MLP-wide)"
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
training: {epochs: 25, lr: 1.0e-3, lr_decay: 0.88, batch_size: 128, seed: 0, lc_windows: 1, threads: 1, device: cpu, loss_es_weights: [1, 45.4, 0]}
out_dir: ../../trained_models
work_dir: ../../runs/train-AdapKoopnet-K3-nodvw
