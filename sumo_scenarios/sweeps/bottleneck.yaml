# Issue #16: the highway bottleneck (sumo_scenarios/bottleneck/) with CAV shares 0/20/30 %
# (a seeded share of all vehicles) under none, AdapKoopPC and the LTI MPC; three seeds
# (SUMO's seed: desired speeds, vehicle types, departures; and the CAV draw), seed-major
# so that an interrupted sweep has complete seeds. At 0 % every controller is none.
# 420 s simulated, metrics from 120 s. About 25 min of CPU on one worker:
#   python -m koopsumo.sweep sumo_scenarios/sweeps/bottleneck.yaml --workers 1
#   python -m koopsumo.report results/sweeps/bottleneck --out results/bottleneck_report.html
name: bottleneck
base: ../bottleneck/bottleneck.yaml
set: {outputs.fcd: false, outputs.parquet: false, outputs.plots: false}
cases:
  - {seed: 1}
  - {seed: 2}
  - {seed: 3}
grid:
  controller.type: [none, adapkooppc, lti_mpc]
  sumo.cav.share: [0.0, 0.2, 0.3]
