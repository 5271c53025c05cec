# Paper Section 6.3.1 (Fig. 11): 50 vehicles, 20 % trucks, CAV penetration 0/10/20/30 %,
# random placement (first vehicle behind the head a CAV), AdapKoopPC with full
# communication. The seed changes the random arrangement.
name: penetration
base: ../large.yaml
set: {outputs.fcd: false, outputs.plots: false, controller.params.preset: paper}
cases:
  - {label: p00, vehicles.penetration: 0.0, controller.type: none}
  - {label: p10, vehicles.penetration: 0.1, controller.type: adapkooppc}
  - {label: p20, vehicles.penetration: 0.2, controller.type: adapkooppc}
  - {label: p30, vehicles.penetration: 0.3, controller.type: adapkooppc}
grid:
  seed: [1, 2, 3]
