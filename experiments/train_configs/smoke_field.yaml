name: _smoke_field
variant: S-AdapKoopnet
data: {type: field, path: ../../../shared/realdata/openacc_astazero_human, max_train_windows: 512, max_eval_windows: 256}
training: {epochs: 2, lr: 1.0e-3, batch_size: 128, seed: 0}
out_dir: /tmp/koop_smoke/models
work_dir: /tmp/koop_smoke/work
