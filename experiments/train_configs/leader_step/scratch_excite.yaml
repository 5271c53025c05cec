name: scratch_excite
variant: AdapKoopnet-KD
description: "issue 14 leader-step diagnosis (not shipped)"
data:
  type: mix
  path:
    - sumo:../../../cache/sumo_events_wide.parquet
    - sumo:../../../cache/sumo_events_excite.parquet
    - field:../../../../shared/realdata/openacc_zalazone_human,../../../../shared/realdata/openacc_astazero_human
  stride: 2
  max_train_windows: 8000
  max_eval_windows: 2000
  split_seed: 0
training: {epochs: 20, lr: 1.0e-3, lr_decay: 0.85, batch_size: 128, seed: 0, lc_windows: 1, threads: 1, device: cpu, init_from: null}
out_dir: ../../../runs/leader_step
work_dir: ../../../runs/leader_step/work-scratch_excite
