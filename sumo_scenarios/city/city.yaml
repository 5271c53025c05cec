# Signalised city grid (issue #16): 4 x 4 junctions 250 m apart, every one a traffic light
# with SUMO's static 90 s program, 2 lanes per direction at 50 km/h, 250 m feeders at the
# fringe; random trips (randomTrips.py, mostly fringe to fringe, >= 600 m) at 2400 veh/h
# for 600 s, 10 % trucks, IDM with the project's car / truck parameters. Built by
# build.sh with netgenerate and randomTrips.py. Metrics from t = 120 s (sumo.warmup).
# CAVs: a seeded 25 % of all vehicles. Seeds 2 and 3 use their own trip files
# (sumo.routes), see sumo_scenarios/sweeps/city.yaml.
#   python -m koopsumo.run sumo_scenarios/city/city.yaml
name: city
seed: 1
sumo:
  config: city.sumocfg
  cav: {share: 0.25}
  warmup: 120
controller: {type: none}
outputs: {fcd: false}
