# AdapKoopnet-K3's recipe on SUMO data only (no real data): how a model trained without real driving
# does on the OpenACC test split (a real data set it has never seen). Not shipped.
name: sumo_only
variant: AdapKoopnet-KD
description: "issue 14: AdapKoopnet-K3's recipe without any real data (wide SUMO + excitation SUMO only), to check generalisation to real data never seen (not shipped)"
data:
  type: mix
  path:
    - sumo:../../../cache/sumo_events_wide.parquet
    - sumo:../../../cache/sumo_events_excite.parquet
  stride: 2
  max_train_windows: 20000
  max_eval_windows: 4000
  split_seed: 0
training: {epochs: 25, lr: 1.0e-3, lr_decay: 0.88, batch_size: 128, seed: 0, lc_windows: 1, threads: 1, device: cpu}
out_dir: ../../../runs/leader_step
work_dir: ../../../runs/leader_step/work-sumo_only
