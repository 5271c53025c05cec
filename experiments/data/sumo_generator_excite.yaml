# Excitation data (issue 14, the leader-step response): heads whose acceleration changes every 0.4-2 s
# (up to 2.5 m/s^2), so that the leader's future is NOT foretold by the follower's history and a model
# must carry its response to the leader in its input channel (A, B) rather than in the encoder. Short
# platoons (6 HDVs) so that most followers see a strongly excited leader. Same drivers as the wide data.
# 200 scenarios x 6 HDVs x 90 s = 1200 car-following events.
seed: 15
n_scenarios: 200
duration: 90
vehicles_per_scenario: 6
truck_share: 0.15
wide_drivers: true
cf_mix: {IDM: 0.3, EIDM: 0.2, Krauss: 0.15, W99: 0.15, ACC: 0.2}
head_mix: {excite: 1.0}
speed_range: [0, 35]
out: ../../cache/sumo_events_excite.parquet
name: exc
