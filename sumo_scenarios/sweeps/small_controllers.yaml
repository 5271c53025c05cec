# Paper Section 6.2 (Table 4, Figs. 9-10): the 10-vehicle system under every controller.
# The arrangement is fixed (small.yaml lists it); the seed only changes SUMO's --seed,
# so repeats measure the spread of the controller's computation time.
#   python -m koopsumo.sweep sumo_scenarios/sweeps/small_controllers.yaml
name: small_controllers
base: ../small.yaml
set: {outputs.fcd: false, outputs.plots: false, controller.params.preset: paper}
cases:
  - {label: none, controller.type: none}
  - {label: basic_mpc, controller.type: basic_mpc}
  - {label: lti_mpc, controller.type: lti_mpc}
  - {label: deep_lcc, controller.type: deep_lcc}
  - {label: adapkooppc, controller.type: adapkooppc}
grid:
  seed: [1, 2, 3]
