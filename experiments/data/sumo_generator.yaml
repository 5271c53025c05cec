# Naturalistic-like SUMO training data for AdapKoopnet (koopsumo.sim.generator).
# 150 scenarios x 12 heterogeneous HDVs x 90 s = 1800 car-following events.
seed: 0
n_scenarios: 150
duration: 90
vehicles_per_scenario: 12
truck_share: 0.2
idm_spread: 0.15
head_mix: {sinusoid: 0.4, brake: 0.3, random: 0.3}
speed_range: [10, 30]
out: ../../cache/sumo_events.parquet
