# AdapKoopnet-K3-hv (issue #28 item 2): AdapKoopnet-K3 (same data, split, caps, epochs, schedule) with the
# dv term taken out of the loss (loss_es_weights [h, v, dv] = [1, 1, 0], in L_P and in L_E's h, v, dv entries).
# Why: K3's fixed dv row is dv(t+1) = v_l(t) - v(t+1) (the leader speed held over a step), while the target is
# dv(t+1) = v_l(t+1) - v(t+1); the two differ by the leader's one-step speed change. dv's scale (1.3 m/s) is a
# sixth of v's (8.6 m/s), so the dv term weighs a speed error 44x as much as the v term does and pulls the
# predicted speed towards v - (v_l(t+1) - v_l(t)). Without it L_P scores h and v, as the evaluator does.
name: AdapKoopnet-K3-hv
variant: AdapKoopnet-KD
description: "AdapKoopnet-K3 retrained with the loss on h and v only (no dv term: the fixed dv row holds the leader speed over a step)"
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
training: {epochs: 25, lr: 1.0e-3, lr_decay: 0.88, batch_size: 128, seed: 0, lc_windows: 1, threads: 1, device: cpu, loss_es_weights: [1, 1, 0]}
out_dir: ../../trained_models
work_dir: ../../runs/train-AdapKoopnet-K3-hv
