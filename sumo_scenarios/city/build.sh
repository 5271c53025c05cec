#!/usr/bin/env bash
# Rebuild the signalised city grid and its demand with SUMO's own tools (needs the venv:
# netgenerate and randomTrips.py from eclipse-sumo). Writes grid.net.xml and
# trips_<seed>.rou.xml (seeds 1-3) from vtypes.rou.xml (hand-written).
set -euo pipefail
cd "$(dirname "$0")"
PY=${PYTHON:-python}
NETGENERATE=$("$PY" -c "import sumolib; print(sumolib.checkBinary('netgenerate'))")
SUMO_HOME=$("$PY" -c "import sumo; print(sumo.SUMO_HOME)")
# 4 x 4 junctions, 250 m blocks, 2 lanes per direction at 13.89 m/s (50 km/h), 250 m
# feeder edges at the fringe; every inner junction is a traffic light with SUMO's
# static program (90 s cycle: 42 s green per direction, yellow 3 s, left turns yield).
"$NETGENERATE" --grid --grid.number 4 --grid.length 250 --grid.attach-length 250 \
  --default.lanenumber 2 --default.speed 13.89 --tls.guess true --no-turnarounds true \
  --output-file grid.net.xml --no-warnings true --seed 1
for seed in 1 2 3; do
  # trips between fringe edges mostly (fringe-factor 10), at least 600 m long;
  # one departure every 1.5 s on average (2400 veh/h into the network), 0-600 s
  "$PY" "$SUMO_HOME/tools/randomTrips.py" -n grid.net.xml -o "trips_$seed.rou.xml" \
    --seed "$seed" -b 0 -e 600 --period 1.5 --binomial 2 --fringe-factor 10 --min-distance 600 \
    --prefix "s${seed}_" --trip-attributes 'type="mix" departLane="best" departSpeed="max"' \
    --additional-files vtypes.rou.xml --validate --remove-loops > /dev/null
  rm -f routes.rou.xml "trips_$seed.rou.alt.xml"
done
