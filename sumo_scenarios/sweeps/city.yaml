# Issue #16: the signalised city grid (sumo_scenarios/city/, 16 traffic lights, 2400 veh/h of
# random trips) with 25 % CAVs under none, AdapKoopPC, the LTI MPC and the basic MPC; three
# seeds, each with its own trip file (randomTrips.py --seed, build.sh) and SUMO seed (vehicle
# types, desired speeds) and CAV draw. Seed-major, so that an interrupted sweep has complete
# seeds. 600 s simulated, metrics from 120 s. Controllers with their current defaults.
#   python -m koopsumo.sweep sumo_scenarios/sweeps/city.yaml --workers 1
#   python -m koopsumo.report results/sweeps/city --out results/city_report.html
name: city
base: ../city/city.yaml
set: {outputs.fcd: false, outputs.parquet: false, outputs.plots: false}
cases:
  - {seed: 1, sumo.routes: [vtypes.rou.xml, trips_1.rou.xml]}
  - {seed: 2, sumo.routes: [vtypes.rou.xml, trips_2.rou.xml]}
  - {seed: 3, sumo.routes: [vtypes.rou.xml, trips_3.rou.xml]}
grid:
  controller.type: [none, adapkooppc, lti_mpc, basic_mpc]
