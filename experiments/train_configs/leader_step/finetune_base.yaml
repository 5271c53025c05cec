name: finetune_base
variant: AdapKoopnet-KD
description: "issue 14 leader-step diagnosis (not shipped)"
data:
  type: mix
  path:
    - sumo:../../../cache/sumo_events_wide.parquet
    - field:../../../../shared/realdata/openacc_zalazone_human,../../../../shared/realdata/openacc_astazero_human
  stride: 2
  max_train_windows: 8000
  max_eval_windows: 2000
  split_seed: 0
training: {epochs: 2, lr: 5.0e-4, lr_decay: 0.8, batch_size: 128, seed: 0, lc_windows: 1, threads: 1, device: cpu, init_from: ../../../trained_models/AdapKoopnet-K2D}
out_dir: ../../../runs/leader_step
work_dir: ../../../runs/leader_step/work-finetune_base
