# Highway bottleneck (issue #16): a 2-lane freeway (30 m/s) with an on-ramp merging over a
# 250 m acceleration lane; 2400 veh/h on the mainline + 550 veh/h from the ramp, 10 % trucks,
# IDM with the project's car / truck parameters and spread desired speeds. The merge's
# capacity is below the demand: the merge breaks down after 120-190 s (seeds 1-3) and the
# jam runs upstream as a stop-and-go wave (about 4 m/s), without any scripted head vehicle.
# Metrics from t = 120 s (sumo.warmup). CAVs: a seeded share of all vehicles (cars and trucks).
#   python -m koopsumo.run sumo_scenarios/bottleneck/bottleneck.yaml
#   python -m koopsumo.sweep sumo_scenarios/sweeps/bottleneck.yaml
name: bottleneck
seed: 1
sumo:
  config: freeway.sumocfg
  cav: {share: 0.2}
  warmup: 120
controller: {type: none}
outputs: {fcd: false}
