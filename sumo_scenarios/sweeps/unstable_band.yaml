# Beyond the paper: the penetration sweep under a disturbance inside the string-unstable
# band of the car IDM (omega = 0.1 rad/s < 0.142; |Gamma| = 1.021 per car, DESIGN.md),
# so waves grow along the uncontrolled platoon instead of being carried.
name: unstable_band
base: ../large.yaml
set: {outputs.fcd: false, outputs.plots: false, head.omega: 0.1, controller.params.preset: paper}
cases:
  - {label: p00, vehicles.penetration: 0.0, controller.type: none}
  - {label: p10, vehicles.penetration: 0.1, controller.type: adapkooppc}
  - {label: p20, vehicles.penetration: 0.2, controller.type: adapkooppc}
  - {label: p30, vehicles.penetration: 0.3, controller.type: adapkooppc}
grid:
  seed: [1, 2, 3]
