# AdapKoopnet-K3-nodv (issue #28 item 2): AdapKoopnet-K3 (same data, split, caps, epochs, schedule) with the
# dv term's weight moved onto v: loss_es_weights [h, v, dv] = [1, 45.4, 0] (in L_P and L_E's h, v, dv entries).
# Why: K3's fixed dv row is dv(t+1) = v_l(t) - v(t+1) (the leader speed held over a step), while the target is
# dv(t+1) = v_l(t+1) - v(t+1); the two differ by the leader's one-step speed change. A speed error is a dv error
# of the same size, and dv's scale (1.2953 m/s) is a sixth of v's (8.628 m/s), so the paper's loss scores speed
# with weight 1 + (8.628 / 1.2953)^2 = 45.4 on v's scaled error AND pulls the predicted speed towards
# v - (v_l(t+1) - v_l(t)). This keeps the speed emphasis (45.4) and drops the offset.
name: AdapKoopnet-K3-nodv
variant: AdapKoopnet-KD
description: "AdapKoopnet-K3 retrained without the dv term (its weight moved onto v: the fixed dv row holds the leader speed over a step)"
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
work_dir: ../../runs/train-AdapKoopnet-K3-nodv
