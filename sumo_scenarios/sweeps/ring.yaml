# The ring road (sumo_scenarios/ring/, issue #25): ring lengths 220-300 m x CAV counts 0-4
# x controllers x seeds (each seed its own random start), 900 s, metrics from 300 s. With
# no CAV only `none` runs. Cases are length-major so an interrupted sweep has whole lengths.
#   koopsumo sweep sumo_scenarios/sweeps/ring.yaml --workers 2
name: ring
base: ../ring/ring.yaml
set: {outputs.parquet: false, outputs.plots: false}
cases:
  - {sumo.net: ring_220.net.xml, sumo.routes: ring_cav0.rou.xml, controller.type: none}
  - {sumo.net: ring_220.net.xml, sumo.routes: ring_cav1.rou.xml, controller.type: adapkooppc}
  - {sumo.net: ring_220.net.xml, sumo.routes: ring_cav1.rou.xml, controller.type: follower_stopper}
  - {sumo.net: ring_220.net.xml, sumo.routes: ring_cav1.rou.xml, controller.type: pi_saturation}
  - {sumo.net: ring_220.net.xml, sumo.routes: ring_cav2.rou.xml, controller.type: adapkooppc}
  - {sumo.net: ring_220.net.xml, sumo.routes: ring_cav2.rou.xml, controller.type: follower_stopper}
  - {sumo.net: ring_220.net.xml, sumo.routes: ring_cav2.rou.xml, controller.type: pi_saturation}
  - {sumo.net: ring_220.net.xml, sumo.routes: ring_cav4.rou.xml, controller.type: adapkooppc}
  - {sumo.net: ring_220.net.xml, sumo.routes: ring_cav4.rou.xml, controller.type: follower_stopper}
  - {sumo.net: ring_220.net.xml, sumo.routes: ring_cav4.rou.xml, controller.type: pi_saturation}
  - {sumo.net: ring_240.net.xml, sumo.routes: ring_cav0.rou.xml, controller.type: none}
  - {sumo.net: ring_240.net.xml, sumo.routes: ring_cav1.rou.xml, controller.type: adapkooppc}
  - {sumo.net: ring_240.net.xml, sumo.routes: ring_cav1.rou.xml, controller.type: follower_stopper}
  - {sumo.net: ring_240.net.xml, sumo.routes: ring_cav1.rou.xml, controller.type: pi_saturation}
  - {sumo.net: ring_240.net.xml, sumo.routes: ring_cav2.rou.xml, controller.type: adapkooppc}
  - {sumo.net: ring_240.net.xml, sumo.routes: ring_cav2.rou.xml, controller.type: follower_stopper}
  - {sumo.net: ring_240.net.xml, sumo.routes: ring_cav2.rou.xml, controller.type: pi_saturation}
  - {sumo.net: ring_240.net.xml, sumo.routes: ring_cav4.rou.xml, controller.type: adapkooppc}
  - {sumo.net: ring_240.net.xml, sumo.routes: ring_cav4.rou.xml, controller.type: follower_stopper}
  - {sumo.net: ring_240.net.xml, sumo.routes: ring_cav4.rou.xml, controller.type: pi_saturation}
  - {sumo.net: ring_260.net.xml, sumo.routes: ring_cav0.rou.xml, controller.type: none}
  - {sumo.net: ring_260.net.xml, sumo.routes: ring_cav1.rou.xml, controller.type: adapkooppc}
  - {sumo.net: ring_260.net.xml, sumo.routes: ring_cav1.rou.xml, controller.type: follower_stopper}
  - {sumo.net: ring_260.net.xml, sumo.routes: ring_cav1.rou.xml, controller.type: pi_saturation}
  - {sumo.net: ring_260.net.xml, sumo.routes: ring_cav2.rou.xml, controller.type: adapkooppc}
  - {sumo.net: ring_260.net.xml, sumo.routes: ring_cav2.rou.xml, controller.type: follower_stopper}
  - {sumo.net: ring_260.net.xml, sumo.routes: ring_cav2.rou.xml, controller.type: pi_saturation}
  - {sumo.net: ring_260.net.xml, sumo.routes: ring_cav4.rou.xml, controller.type: adapkooppc}
  - {sumo.net: ring_260.net.xml, sumo.routes: ring_cav4.rou.xml, controller.type: follower_stopper}
  - {sumo.net: ring_260.net.xml, sumo.routes: ring_cav4.rou.xml, controller.type: pi_saturation}
  - {sumo.net: ring_280.net.xml, sumo.routes: ring_cav0.rou.xml, controller.type: none}
  - {sumo.net: ring_280.net.xml, sumo.routes: ring_cav1.rou.xml, controller.type: adapkooppc}
  - {sumo.net: ring_280.net.xml, sumo.routes: ring_cav1.rou.xml, controller.type: follower_stopper}
  - {sumo.net: ring_280.net.xml, sumo.routes: ring_cav1.rou.xml, controller.type: pi_saturation}
  - {sumo.net: ring_280.net.xml, sumo.routes: ring_cav2.rou.xml, controller.type: adapkooppc}
  - {sumo.net: ring_280.net.xml, sumo.routes: ring_cav2.rou.xml, controller.type: follower_stopper}
  - {sumo.net: ring_280.net.xml, sumo.routes: ring_cav2.rou.xml, controller.type: pi_saturation}
  - {sumo.net: ring_280.net.xml, sumo.routes: ring_cav4.rou.xml, controller.type: adapkooppc}
  - {sumo.net: ring_280.net.xml, sumo.routes: ring_cav4.rou.xml, controller.type: follower_stopper}
  - {sumo.net: ring_280.net.xml, sumo.routes: ring_cav4.rou.xml, controller.type: pi_saturation}
  - {sumo.net: ring_300.net.xml, sumo.routes: ring_cav0.rou.xml, controller.type: none}
  - {sumo.net: ring_300.net.xml, sumo.routes: ring_cav1.rou.xml, controller.type: adapkooppc}
  - {sumo.net: ring_300.net.xml, sumo.routes: ring_cav1.rou.xml, controller.type: follower_stopper}
  - {sumo.net: ring_300.net.xml, sumo.routes: ring_cav1.rou.xml, controller.type: pi_saturation}
  - {sumo.net: ring_300.net.xml, sumo.routes: ring_cav2.rou.xml, controller.type: adapkooppc}
  - {sumo.net: ring_300.net.xml, sumo.routes: ring_cav2.rou.xml, controller.type: follower_stopper}
  - {sumo.net: ring_300.net.xml, sumo.routes: ring_cav2.rou.xml, controller.type: pi_saturation}
  - {sumo.net: ring_300.net.xml, sumo.routes: ring_cav4.rou.xml, controller.type: adapkooppc}
  - {sumo.net: ring_300.net.xml, sumo.routes: ring_cav4.rou.xml, controller.type: follower_stopper}
  - {sumo.net: ring_300.net.xml, sumo.routes: ring_cav4.rou.xml, controller.type: pi_saturation}
grid:
  seed: [1, 2]
