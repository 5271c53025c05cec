# The ring road of Stern et al. (2018, Transportation Research Part C 89): 22 vehicles on a
# 260 m single-lane ring, one of them a CAV, IDM drivers a = 1, b = 1.5 m/s^2, T = 1 s,
# s0 = 2 m, v0 = 30 m/s, length 5 m (the route file's vTypes; no `vtypes` block: every
# controller reads the drivers SUMO simulates). Every vehicle starts at rest at a free
# random position drawn from the seed, and stop-and-go forms by itself within a minute.
# 900 s, metrics from 300 s. Other lengths (220-300 m) and CAV counts (0-4): the sweep
# sumo_scenarios/sweeps/ring.yaml; rebuilt by build.py.
#   koopsumo run sumo_scenarios/ring/ring.yaml --set controller.type=adapkooppc
name: ring
seed: 1
duration: 900
sumo:
  net: ring_260.net.xml
  routes: ring_cav1.rou.xml
  cav: {vtype: cav}
  warmup: 300
controller: {type: none}
outputs: {fcd: false}
