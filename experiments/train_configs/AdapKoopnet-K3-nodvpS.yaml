# AdapKoopnet-K3-nodvpS (issue #28 item 2): AdapKoopnet-K3-nodvp (prediction loss alone, dv's weight moved onto v)
# with a penalty on A's spectrum instead of L_E: w * sum(relu(|eig(A)| - 0.998)^2), w = 100, every batch.
# Why: K3-nodvp is the best model at 1.2 s on the generated splits but its A has an eigenvalue of 1.0245, so
# rollouts past F run away; L_E (which bounds them in K3-nodv) also constrains the learned features and costs
# speed inside F. nodvp with L_E kept is K3-nodv's config exactly, so the variant here bounds A alone.
name: AdapKoopnet-K3-nodvpS
variant: AdapKoopnet-KD
description: "AdapKoopnet-K3-nodvp (prediction loss alone, no dv term) with a penalty that keeps A's eigenvalues within 0.998"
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
work_dir: ../../runs/train-AdapKoopnet-K3-nodvpS
