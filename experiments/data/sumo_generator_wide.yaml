# Wider SUMO training data (issue 14 item 1; koopsumo.sim.generator):
# 300 scenarios x 12 HDVs x 90 s = 3600 car-following events, 0-35 m/s incl. stop-and-go with
# full stops and restarts, drivers log-uniform over wide ranges, five SUMO car-following models.
seed: 14
n_scenarios: 300
duration: 90
vehicles_per_scenario: 12
truck_share: 0.15
wide_drivers: true
cf_mix: {IDM: 0.3, EIDM: 0.2, Krauss: 0.15, W99: 0.15, ACC: 0.2}
head_mix: {sinusoid: 0.2, brake: 0.2, random: 0.25, stopgo: 0.35}
full_stop_share: 0.5
speed_range: [0, 35]
out: ../../cache/sumo_events_wide.parquet
