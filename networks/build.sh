#!/usr/bin/env bash
# Regenerates every scenario network (<name>/<name>.net.xml) from its plain-XML
# sources with SUMO 1.15 netconvert, then checks each loads in sumo. The plain
# XML of s_turns and city is itself written by <name>/gen_plain.py; pass
# --plain to rerun those generators first. networks/demo has its own build.sh
# (owned by the bridge) and is rebuilt by it.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"

if [ "${1:-}" = "--plain" ]; then
  /usr/bin/python3 s_turns/gen_plain.py
  /usr/bin/python3 city/gen_plain.py
fi

# Same frame as the plain XML (no offset), no U-turns, deterministic.
COMMON=(--offset.disable-normalization true --no-turnarounds true
        --tls.default-type static --junctions.join false --seed 1
        --junctions.corner-detail 5)

build() {  # build NAME [extra netconvert options...]
  local name="$1"; shift
  local args=(--node-files "$name/$name.nod.xml" --edge-files "$name/$name.edg.xml")
  [ -f "$name/$name.con.xml" ] && args+=(--connection-files "$name/$name.con.xml")
  [ -f "$name/$name.tll.xml" ] && args+=(--tllogic-files "$name/$name.tll.xml")
  [ -f "$name/$name.typ.xml" ] && args+=(--type-files "$name/$name.typ.xml")
  netconvert "${args[@]}" "${COMMON[@]}" "$@" --output-file "$name/$name.net.xml"
  sumo -n "$name/$name.net.xml" --end 1 --no-step-log true >/dev/null
  echo "built $name/$name.net.xml"
}

build bicycle
build jaywalk --walkingareas true
build highway
build dense_turn
build car_entering
build s_turns
build city --walkingareas true
