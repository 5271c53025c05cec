# AdapKoopnet fine-tuned on the OpenACC training split (ZalaZONE + AstaZero human drivers),
# starting from the SUMO-trained AdapKoopnet (its normalisation is kept).
name: AdapKoopnet-OpenACC
variant: AdapKoopnet
description: "AdapKoopnet pre-trained on SUMO data, fine-tuned on the OpenACC (JRC, CC BY 4.0) human-driving training split"
data:
  type: field
  path: [../../../shared/realdata/openacc_zalazone_human, ../../../shared/realdata/openacc_astazero_human]
  stride: 2
  max_train_windows: 6000
  max_eval_windows: 8000
  split_seed: 0
training: {epochs: 2, lr: 5.0e-4, lr_decay: 0.6, batch_size: 128, seed: 0, lc_windows: 1, threads: 1,
           init_from: ../../trained_models/AdapKoopnet}
out_dir: ../../trained_models
