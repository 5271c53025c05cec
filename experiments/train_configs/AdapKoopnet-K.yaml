# AdapKoopnet-K: PHYSICS-STRUCTURED AdapKoopnet (not in the paper; see koopsumo/models/koopnet.py).
# Koopman state s = [h, v, dv, a in physical units (raw last input step), GLU-fused features (d - 4)];
# the h, v, dv rows of A, B are FIXED to the one-step kinematics (dt = 0.12 s, leader speed held),
# the a and g rows learned and bias-free; C = [I_3, 0] fixed; loss L_P + L_E, DWA-weighted.
# Same SUMO data and split as AdapKoopnet. Budget run on a shared 2-core CPU (threads: 1).
name: AdapKoopnet-K
variant: AdapKoopnet-K
description: "Physics-structured AdapKoopnet (s = [h, v, dv, a, g], fixed kinematic rows of A, B for h, v, dv, C = [I, 0]; a documented departure from the paper) trained on SUMO-generated heterogeneous-IDM car-following data (budget run)"
data:
  type: sumo
  path: ../../cache/sumo_events.parquet
  stride: 6
  max_train_windows: 20000
  max_eval_windows: 8000
  split_seed: 0
training: {epochs: 3, lr: 1.0e-3, lr_decay: 0.8, batch_size: 128, seed: 0, lc_windows: 1, threads: 1}
out_dir: ../../trained_models
