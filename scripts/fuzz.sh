#!/usr/bin/env bash
# Fuzz campaign of the readers of user files (issue 16): seeds each libFuzzer
# target's corpus from the shipped files (and a short run directory made by the
# given build's autonovi), then runs each target for FUZZ_SECONDS under ASan +
# UBSan. Fails on any finding (crash, sanitizer report, leak, timeout, memory
# limit); the reproducer is left in FUZZ_DIR/findings/.
#
#   scripts/fuzz.sh BUILD_DIR            (BUILD_DIR configured with AUTONOVI_FUZZ=ON)
#   FUZZ_SECONDS=60  seconds per target (default 60)
#   FUZZ_TARGETS="net_reader_fuzz sweep_fuzz"   a subset
#   JOBS=2           targets fuzzed at once
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
BUILD="$(cd "${1:?usage: scripts/fuzz.sh BUILD_DIR}" && pwd)"
BIN="$BUILD/bin"
SECONDS_PER_TARGET="${FUZZ_SECONDS:-60}"
FUZZ_DIR="$BUILD/fuzz"
CORPUS="$FUZZ_DIR/corpus"
FIND="$FUZZ_DIR/findings"
TARGETS=(${FUZZ_TARGETS:-net_reader_fuzz scenario_fuzz sweep_fuzz sumocfg_fuzz run_config_fuzz fcd_fuzz plan_overlay_fuzz planner_csv_fuzz})

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$ROOT/tests/sanitizers/lsan.supp:print_suppressions=0}"

# ---- seed corpora (from the shipped files, regenerated each campaign) ----
rm -rf "$CORPUS" "$FIND"
mkdir -p "$CORPUS" "$FIND"
for t in "${TARGETS[@]}"; do mkdir -p "$CORPUS/$t"; done
seed() {  # seed TARGET FILE...
  local t="$1"; shift
  [ -d "$CORPUS/$t" ] || return 0
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$CORPUS/$t/$(echo "$f" | tr / _)"; done
  return 0
}
cd "$ROOT"
# Earlier findings (minimized, checked in) seed their target too.
for t in "${TARGETS[@]}"; do seed "$t" tests/fuzz/regressions/"$t"/*; done
seed net_reader_fuzz networks/*/*.net.xml
seed scenario_fuzz experiments/scenarios/*.json
# Configurations: sectioned (what `sumo --save-configuration` writes), with
# file lists and times, one per shipped scenario's network and routes.
if [ -d "$CORPUS/sumocfg_fuzz" ]; then
  for sc in highway dense_turn city; do
    routes=$(ls routes/${sc}*.rou.xml 2>/dev/null | paste -sd, -)
    cat > "$CORPUS/sumocfg_fuzz/$sc.sumocfg" <<CFG
<?xml version="1.0" encoding="UTF-8"?>
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">
    <input>
        <net-file value="networks/$sc/$sc.net.xml"/>
        <route-files value="$routes"/>
        <additional-files value=""/>
    </input>
    <time>
        <begin value="0"/>
        <end value="1:30"/>
        <step-length value="0.05"/>
    </time>
    <random_number>
        <seed value="42"/>
    </random_number>
</configuration>
CFG
  done
fi
# Sweep files: the README's keys, one file each way of giving them.
if [ -d "$CORPUS/sweep_fuzz" ]; then
  printf '%s\n' '{"scenario": "highway:empty", "vehicles": ["hatchback", "suv"], "densities": [5, 15, 30], "seeds": [1, 2, 3], "end_s": 30, "jobs": 2, "out": "out/sweep"}' > "$CORPUS/sweep_fuzz/list.json"
  printf '%s\n' '{"scenario": "city", "vehicles": "hatchback,suv", "densities": [{"vehicles_per_km_lane": 5, "pedestrians_per_hour": 100}, 20], "pedestrians_per_hour": [100, 800], "cyclists_per_hour": 60, "replace_routes": true, "full_evaluation": false, "candidates": [50, 150], "driver": "sumo", "plots": true}' > "$CORPUS/sweep_fuzz/objects.json"
fi
# A run directory: a short closed-loop run of this build.
RUN="$FUZZ_DIR/seed_run"
if [ -d "$CORPUS/run_config_fuzz" ] || [ -d "$CORPUS/fcd_fuzz" ] || [ -d "$CORPUS/plan_overlay_fuzz" ] || [ -d "$CORPUS/planner_csv_fuzz" ]; then
  rm -rf "$RUN"
  echo "fuzz: making the seed run directory ($RUN)"
  "$BIN/autonovi" run highway:empty --vehicle hatchback --end 2 --out "$RUN" > "$FUZZ_DIR/seed_run.log" 2>&1 || {
    echo "fuzz: the seed run failed:"; tail -20 "$FUZZ_DIR/seed_run.log"; exit 1; }
  seed run_config_fuzz "$RUN/config.json"
  seed fcd_fuzz "$RUN/fcd.xml"
  seed plan_overlay_fuzz "$RUN/plan_overlay.csv"
  seed planner_csv_fuzz "$RUN/planner.csv"
fi

# ---- campaigns ----
max_len() {
  case "$1" in
    net_reader_fuzz) echo 40000 ;;
    fcd_fuzz|plan_overlay_fuzz|planner_csv_fuzz) echo 20000 ;;
    *) echo 8192 ;;
  esac
}
dict() {
  case "$1" in
    net_reader_fuzz|fcd_fuzz|sumocfg_fuzz) echo "$ROOT/tests/fuzz/xml.dict" ;;
    plan_overlay_fuzz|planner_csv_fuzz) echo "$ROOT/tests/fuzz/csv.dict" ;;
    *) echo "$ROOT/tests/fuzz/json.dict" ;;
  esac
}
run_one() {  # run_one TARGET -> log in FUZZ_DIR/TARGET.log
  local t="$1" log="$FUZZ_DIR/$1.log"
  mkdir -p "$FIND/$t"
  # -timeout: one input taking 10 s is a hang; -rss_limit_mb / -malloc_limit_mb:
  # allocation without bound. Leaks are findings too.
  if (cd "$FIND/$t" && "$BIN/$t" "$CORPUS/$t" -max_total_time="$SECONDS_PER_TARGET" -max_len="$(max_len "$t")" -dict="$(dict "$t")" \
        -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 -print_final_stats=1 \
        -artifact_prefix="$FIND/$t/") > "$log" 2>&1; then
    echo "ok"
  else
    echo "FAILED"
  fi > "$FUZZ_DIR/$t.result"
}
start=$(date +%s)
pids=()
for t in "${TARGETS[@]}"; do
  [ -x "$BIN/$t" ] || { echo "fuzz: $BIN/$t is not built (configure with -DAUTONOVI_FUZZ=ON)"; exit 1; }
  run_one "$t" &
  pids+=($!)
  while [ "$(jobs -rp | wc -l)" -ge "${JOBS:-2}" ]; do sleep 1; done
done
wait
status=0
printf 'fuzz: %-20s %10s %8s %6s  %s\n' target executions exec/s cov result
for t in "${TARGETS[@]}"; do
  log="$FUZZ_DIR/$t.log"
  runs=$(grep -oE 'stat::number_of_executed_units:[[:space:]]+[0-9]+' "$log" | grep -oE '[0-9]+$' || echo "?")
  rate=$(grep -oE 'stat::average_exec_per_sec:[[:space:]]+[0-9]+' "$log" | grep -oE '[0-9]+$' || echo "?")
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | grep -oE '[0-9]+' || echo "?")
  res=$(cat "$FUZZ_DIR/$t.result")
  printf 'fuzz: %-20s %10s %8s %6s  %s\n' "$t" "$runs" "$rate" "$cov" "$res"
  if [ "$res" != ok ]; then
    status=1
    echo "fuzz: $t found a problem; reproducer(s): $(ls "$FIND/$t" | tr '\n' ' ')"
    grep -E 'ERROR|runtime error|SUMMARY|error does not start|deadly signal|Test unit written' "$log" | head -10 | sed 's/^/fuzz:   /'
  fi
done
echo "fuzz: campaign took $(( $(date +%s) - start )) s (${SECONDS_PER_TARGET} s per target, ${JOBS:-2} at a time)"
exit $status
