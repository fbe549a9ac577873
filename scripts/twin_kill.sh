#!/usr/bin/env bash
# What a kill -9 during `shm_twin ingest` does to the twin file: 20 ingests of distinct survey runs
# of one bridge, each killed by SIGKILL at a random moment of its run (some before it opens the
# file, some inside its transaction, some after it returned). After every one the file must pass
# PRAGMA integrity_check and hold exactly the runs whose ingest returned. Then two ingests at once,
# which must both land (serialised by SQLite's lock), the file intact.
#
#   scripts/twin_kill.sh                 # build dir "build", 20 ingests
#   BUILD=build-dev INGESTS=50 scripts/twin_kill.sh
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${BUILD:-build}"
[[ "$BUILD" = /* ]] || BUILD="$ROOT/$BUILD"
TWIN="$BUILD/apps/shm_twin"
COSIM="$BUILD/apps/shm_cosim"
INGESTS="${INGESTS:-20}"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
for b in "$TWIN" "$COSIM"; do
  if [[ ! -x "$b" ]]; then
    echo "twin_kill.sh: $b not found; build it first: cmake --build $BUILD -j2 --target app_shm_twin shm_cosim" >&2
    exit 2
  fi
done
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT

# Distinct runs of the shipped bridge: no traffic, many cracks, so an ingest has rows to write.
for i in $(seq 1 $((INGESTS + 2))); do
  "$COSIM" --density none --policy lawnmower --cracks 10 --false-cracks 5 --episodes 1 --seed "$((9000 + i))" \
    --quiet --out "$WORK/run$i" >/dev/null
done
date_of() { /usr/bin/python3 -c "import datetime,sys; print(datetime.date(2026,1,1)+datetime.timedelta(days=int(sys.argv[1])))" "$1"; }

# How long one ingest takes, for the kill moments.
start=$(date +%s%N)
"$TWIN" ingest "$WORK/probe.gpkg" "$WORK/run1" --date 2026-01-01 >/dev/null
span_us=$(( ($(date +%s%N) - start) / 1000 ))
echo "one ingest: $((span_us / 1000)) ms; kills at random in [0, $((span_us * 3 / 2 / 1000))] ms"

check() {  # file, expected identities (one per line) -> prints the verdict, fails on a mismatch
  /usr/bin/python3 - "$1" "$2" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
ok = db.execute("PRAGMA integrity_check").fetchone()[0]
have = sorted(r[0] for r in db.execute("SELECT source FROM surveys")) if db.execute(
    "SELECT 1 FROM sqlite_master WHERE name='surveys'").fetchone() else []
want = sorted(l for l in open(sys.argv[2]).read().split("\n") if l)
if ok != "ok" or have != want:
    print(f"FAIL integrity={ok} surveys={len(have)} expected={len(want)}")
    sys.exit(1)
print(f"integrity ok, {len(have)} surveys as expected")
PY
}

GPKG="$WORK/twin.gpkg"
: >"$WORK/returned"
killed=0
returned=0
for i in $(seq 1 "$INGESTS"); do
  run="$WORK/run$i"
  delay_us=$(( RANDOM * 32768 + RANDOM ))
  delay_us=$(( delay_us % (span_us * 3 / 2 + 1) ))
  "$TWIN" ingest "$GPKG" "$run" --date "$(date_of "$i")" >/dev/null 2>&1 &
  pid=$!
  sleep "$(awk -v u="$delay_us" 'BEGIN { printf "%.6f", u / 1e6 }')"
  kill -9 "$pid" 2>/dev/null || true
  if wait "$pid"; then
    status=returned
    returned=$((returned + 1))
    realpath "$run" >>"$WORK/returned"
  else
    status=killed
    killed=$((killed + 1))
  fi
  printf 'ingest %2d: kill at %4d ms, %-8s ' "$i" "$((delay_us / 1000))" "$status"
  check "$GPKG" "$WORK/returned"
done
echo "$INGESTS ingests: $returned returned, $killed killed; the file intact after every one"

# Two at once: both land, one after the other.
a="$WORK/run$((INGESTS + 1))" b="$WORK/run$((INGESTS + 2))"
"$TWIN" ingest "$GPKG" "$a" --date "$(date_of 100)" >/dev/null &
pa=$!
"$TWIN" ingest "$GPKG" "$b" --date "$(date_of 100)" >/dev/null &
pb=$!
wait "$pa"
wait "$pb"
realpath "$a" >>"$WORK/returned"
realpath "$b" >>"$WORK/returned"
printf 'two ingests at once: '
check "$GPKG" "$WORK/returned"
