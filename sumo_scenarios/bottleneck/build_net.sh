#!/usr/bin/env bash
# Rebuild freeway.net.xml from the plain XML files (needs the venv: netconvert from eclipse-sumo).
set -euo pipefail
cd "$(dirname "$0")"
NETCONVERT=$(python -c "import sumolib; print(sumolib.checkBinary('netconvert'))")
"$NETCONVERT" --node-files freeway.nod.xml --edge-files freeway.edg.xml --connection-files freeway.con.xml \
  --output-file freeway.net.xml --no-turnarounds true --no-warnings true
