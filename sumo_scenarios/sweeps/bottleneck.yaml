# Issue #16: the highway bottleneck (sumo_scenarios/bottleneck/) with CAV shares 0/20/30 %
# (a seeded share of all vehicles) under AdapKoopPC and the LTI MPC, against none; three
# seeds (SUMO's seed: desired speeds, vehicle types, departures; and the CAV draw).
# 420 s simulated, metrics from 120 s. About 25 min of CPU on one worker:
#   python -m koopsumo.sweep sumo_scenarios/sweeps/bottleneck.yaml --workers 1
#   python -m koopsumo.report results/sweeps/bottleneck --out results/bottleneck_report.html
name: bottleneck
base: ../bottleneck/bottleneck.yaml
set: {outputs.fcd: false, outputs.parquet: false, outputs.plots: false}
cases:
  - {label: none, controller.type: none, sumo.cav.share: 0.0}
  - {label: adapkooppc, controller.type: adapkooppc, sumo.cav.share: 0.2}
  - {label: adapkooppc, controller.type: adapkooppc, sumo.cav.share: 0.3}
  - {label: lti_mpc, controller.type: lti_mpc, sumo.cav.share: 0.2}
  - {label: lti_mpc, controller.type: lti_mpc, sumo.cav.share: 0.3}
grid:
  seed: [1, 2, 3]
