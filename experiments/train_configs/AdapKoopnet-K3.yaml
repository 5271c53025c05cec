# AdapKoopnet-K3 (issue 14): AdapKoopnet-K's physics-structured state and fixed kinematic rows with the
# window-MLP encoder (variant AdapKoopnet-KD's architecture), trained directly (not distilled) from scratch on
#   - the wide SUMO data (experiments/data/sumo_generator_wide.yaml: 0-35 m/s, stop-and-go, IDM/EIDM/Krauss/W99/ACC),
#   - the EXCITATION SUMO data (experiments/data/sumo_generator_excite.yaml: leaders whose acceleration changes
#     every 0.4-2 s, so that the follower's history does not foretell the leader's future and the response to
#     the leader is identifiable; docs/RESULTS.md "Models of real drivers"),
#   - the OpenACC training split (human drivers; ../shared/realdata beside the checkout),
# each split by group (7:1:2, seed 0) and capped at 20000 training windows on its own.
# CPU budget run (threads: 1): about 5 min of data preparation and 5-10 min of training on a shared 2-core CPU.
name: AdapKoopnet-K3
variant: AdapKoopnet-KD
description: "Physics-structured AdapKoopnet (AdapKoopnet-K's state and kinematic rows) with the window-MLP encoder, trained from scratch on wide SUMO data, SUMO excitation data (unpredictable leaders) and the OpenACC training split (budget run)"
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
training: {epochs: 25, lr: 1.0e-3, lr_decay: 0.88, batch_size: 128, seed: 0, lc_windows: 1, threads: 1, device: cpu}
out_dir: ../../trained_models
work_dir: ../../runs/train-AdapKoopnet-K3
