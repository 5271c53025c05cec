# Issue #16: the highway bottleneck (sumo_scenarios/bottleneck/, 2400 + 550 veh/h) with CAV
# shares 0/20/30 % (a seeded share of all vehicles) under none, AdapKoopPC, the LTI MPC and
# the basic MPC, three seeds (SUMO's seed: desired speeds, vehicle types, departures; and
# the CAV draw); then 10 % and 40 % for seed 1. Explicit cases in priority order: none and
# AdapKoopPC for every seed first, then the baselines at 20 %, then at 30 %, then 10 / 40 %,
# so that an interrupted sweep has complete seeds of what it has. At 0 % every controller is none (no CAV
# to control), so 0 % runs only none. 420 s simulated, metrics from 120 s. Controllers with
# their current defaults.
#   python -m koopsumo.sweep sumo_scenarios/sweeps/bottleneck.yaml --workers 1
#   python -m koopsumo.report results/sweeps/bottleneck --out results/bottleneck_report.html
name: bottleneck
base: ../bottleneck/bottleneck.yaml
set: {outputs.fcd: false, outputs.parquet: false, outputs.plots: false}
cases:
  - {seed: 1, controller.type: none, sumo.cav.share: 0.0}
  - {seed: 1, controller.type: adapkooppc, sumo.cav.share: 0.2}
  - {seed: 1, controller.type: adapkooppc, sumo.cav.share: 0.3}
  - {seed: 2, controller.type: none, sumo.cav.share: 0.0}
  - {seed: 2, controller.type: adapkooppc, sumo.cav.share: 0.2}
  - {seed: 2, controller.type: adapkooppc, sumo.cav.share: 0.3}
  - {seed: 3, controller.type: none, sumo.cav.share: 0.0}
  - {seed: 3, controller.type: adapkooppc, sumo.cav.share: 0.2}
  - {seed: 3, controller.type: adapkooppc, sumo.cav.share: 0.3}
  - {seed: 1, controller.type: lti_mpc, sumo.cav.share: 0.2}
  - {seed: 1, controller.type: basic_mpc, sumo.cav.share: 0.2}
  - {seed: 2, controller.type: lti_mpc, sumo.cav.share: 0.2}
  - {seed: 2, controller.type: basic_mpc, sumo.cav.share: 0.2}
  - {seed: 3, controller.type: lti_mpc, sumo.cav.share: 0.2}
  - {seed: 3, controller.type: basic_mpc, sumo.cav.share: 0.2}
  - {seed: 1, controller.type: lti_mpc, sumo.cav.share: 0.3}
  - {seed: 1, controller.type: basic_mpc, sumo.cav.share: 0.3}
  - {seed: 2, controller.type: lti_mpc, sumo.cav.share: 0.3}
  - {seed: 2, controller.type: basic_mpc, sumo.cav.share: 0.3}
  - {seed: 3, controller.type: lti_mpc, sumo.cav.share: 0.3}
  - {seed: 3, controller.type: basic_mpc, sumo.cav.share: 0.3}
  - {seed: 1, controller.type: adapkooppc, sumo.cav.share: 0.1}
  - {seed: 1, controller.type: adapkooppc, sumo.cav.share: 0.4}
  - {seed: 1, controller.type: lti_mpc, sumo.cav.share: 0.1}
  - {seed: 1, controller.type: lti_mpc, sumo.cav.share: 0.4}
  - {seed: 1, controller.type: basic_mpc, sumo.cav.share: 0.1}
  - {seed: 1, controller.type: basic_mpc, sumo.cav.share: 0.4}
