# The ring of ring.yaml with noisy drivers: SUMO's EIDM with estimation errors of speed and
# gap and a reaction time of 0.5 s (route file ring_noisy_cav1.rou.xml), one CAV.
#   koopsumo run sumo_scenarios/ring/ring_noisy.yaml --set controller.type=adapkooppc
name: ring_noisy
seed: 1
duration: 900
sumo:
  net: ring_260.net.xml
  routes: ring_noisy_cav1.rou.xml
  cav: {vtype: cav}
  warmup: 300
controller: {type: none}
outputs: {fcd: false}
