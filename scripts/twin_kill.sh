#!/usr/bin/env bash
# What a kill -9 during `shm_twin ingest` does to the twin file: 20 ingests of distinct survey runs
# of one bridge, each killed by SIGKILL: the odd ones at a random moment between half and 1.2 times
# an ingest's duration (before its transaction, after its commit, or after it returned), the even
# ones the moment their rollback journal appears (inside their transaction, which takes a few ms). After every one the file must pass
# PRAGMA integrity_check and hold exactly the runs whose ingest returned, plus the killed one when
# the kill came between its COMMIT and its exit (the run is in; ingesting it again is a no-op).
# Then two ingests at once, which must both land (serialised by SQLite's lock), the file intact.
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
echo "one ingest: $((span_us / 1000)) ms; kills at random in [$((span_us / 2000)), $((span_us * 12 / 10000))] ms"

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

holds() {  # file, run folder -> true when the twin holds that run (read only: a hot journal stays)
  [[ -e "$1" ]] || return 1
  /usr/bin/python3 - "$1" "$2" <<'PY'
import sqlite3, sys
db = sqlite3.connect(f"file:{sys.argv[1]}?mode=ro", uri=True)
try:
    sys.exit(0 if db.execute("SELECT 1 FROM surveys WHERE source = ?", (sys.argv[2],)).fetchone() else 1)
except sqlite3.OperationalError:
    sys.exit(1)
PY
}

GPKG="$WORK/twin.gpkg"
: >"$WORK/returned"
killed=0
inside=0
after=0
returned=0
for i in $(seq 1 "$INGESTS"); do
  run="$WORK/run$i"
  delay_us=$(( RANDOM * 32768 + RANDOM ))
  delay_us=$(( span_us / 2 + delay_us % (span_us * 7 / 10 + 1) ))
  "$TWIN" ingest "$GPKG" "$run" --date "$(date_of "$i")" >/dev/null 2>&1 &
  pid=$!
  in_journal=0
  if (( i % 2 )); then
    sleep "$(awk -v u="$delay_us" 'BEGIN { printf "%.6f", u / 1e6 }')"
    when="at $((delay_us / 1000)) ms"
  else
    # The moment it writes its rollback journal: inside its transaction. (A journal a kill left
    # before the transaction wrote anything is not hot and stays until the next writer reuses it.)
    set +e
    /usr/bin/python3 - "$GPKG-journal" "$pid" <<'PY'
import os, signal, sys, time
journal, pid = sys.argv[1], int(sys.argv[2])
start = time.time_ns()
while True:
    try:
        st = os.stat(journal)
        if st.st_size > 0 and st.st_mtime_ns >= start:
            break
    except FileNotFoundError:
        pass
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        sys.exit(0)
os.kill(pid, signal.SIGKILL)
sys.exit(3)
PY
    [[ $? -eq 3 ]] && in_journal=1
    set -e
    when="in its journal"
  fi
  kill -9 "$pid" 2>/dev/null || true
  if { wait "$pid"; } 2>/dev/null; then
    status=returned
    returned=$((returned + 1))
    realpath "$run" >>"$WORK/returned"
  elif holds "$GPKG" "$(realpath "$run")"; then  # killed between its COMMIT and its exit
    status=killed-after-commit
    after=$((after + 1))
    realpath "$run" >>"$WORK/returned"
  elif (( in_journal )); then
    status=killed-in-transaction
    inside=$((inside + 1))
  else
    status=killed
    killed=$((killed + 1))
  fi
  printf 'ingest %2d: kill %-14s %-22s ' "$i" "$when," "$status"
  check "$GPKG" "$WORK/returned"
done
echo "$INGESTS ingests: $returned returned, $after killed after their commit, $inside killed inside their transaction," \
  "$killed killed at another moment; the file intact after every one, holding exactly the committed runs"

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
