#!/usr/bin/env bash
# Regenerates demo.net.xml from the plain-XML sources (SUMO 1.15 netconvert).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
netconvert --node-files demo.nod.xml --edge-files demo.edg.xml \
  --connection-files demo.con.xml --output-file demo.net.xml \
  --offset.disable-normalization true --no-turnarounds true \
  --tls.default-type static --junctions.join false --seed 1 --no-warnings false
