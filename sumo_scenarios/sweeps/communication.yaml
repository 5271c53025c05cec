# Paper Section 6.3.2 (Fig. 12): communication range degraded to the follower only,
# penetration 10/20/30 %, beside the same runs with full communication (those are the
# penetration sweep's runs: same scenario, same run folder when runs_dir is shared).
name: communication
base: ../large.yaml
set: {outputs.fcd: false, outputs.plots: false, controller.type: adapkooppc, controller.params.preset: paper}
cases:
  - {label: full}                       # default communication: full
  - {label: follower_only, controller.params.systems.communication: follower_only}
grid:
  vehicles.penetration: [0.1, 0.2, 0.3]
  seed: [1, 2, 3]
