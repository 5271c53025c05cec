# AdapKoopnet-SI (formerly AdapKoopnet-S): STATE-INCLUSIVE AdapKoopnet (not in the paper; see koopsumo/models/koopnet.py).
# Koopman state s = [h, v, dv scaled by es_scale, GLU-fused features (d - 3)], decoder C = [I_3, 0]
# fixed, A and B learned and bias-free; loss L_P + L_E (L_C is identically 0), DWA-weighted.
# Same SUMO data and split as AdapKoopnet. Budget run on a shared 2-core CPU (threads: 1).
name: AdapKoopnet-SI
variant: AdapKoopnet-SI
description: "State-inclusive AdapKoopnet (s = [es_scaled, g], C = [I, 0] fixed; a documented departure from the paper) trained on SUMO-generated heterogeneous-IDM car-following data (budget run)"
data:
  type: sumo
  path: ../../cache/sumo_events.parquet
  stride: 6
  max_train_windows: 30000
  max_eval_windows: 8000
  split_seed: 0
training: {epochs: 5, lr: 1.0e-3, lr_decay: 0.8, batch_size: 128, seed: 0, lc_windows: 1, threads: 1}
out_dir: ../../trained_models
