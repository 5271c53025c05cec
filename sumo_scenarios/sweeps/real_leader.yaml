# Beyond the paper: the penetration sweep behind a measured human leader: the OpenACC
# AstaZero platoon-3 leader speed (25 -> 16.5 -> 25 -> 16.5 m/s over 180 s; built by
# experiments/make_openacc_trace.py, which documents the window and its +0.29 m/s offset).
name: real_leader
base: ../large.yaml
set:
  outputs.fcd: false
  outputs.plots: false
  controller.params.preset: paper
  head: {type: trace, file: traces/openacc_platoon3_leader.csv}
cases:
  - {label: p00, vehicles.penetration: 0.0, controller.type: none}
  - {label: p10, vehicles.penetration: 0.1, controller.type: adapkooppc}
  - {label: p20, vehicles.penetration: 0.2, controller.type: adapkooppc}
  - {label: p30, vehicles.penetration: 0.3, controller.type: adapkooppc}
grid:
  seed: [1, 2, 3]
